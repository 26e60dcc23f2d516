#include "core/cli/suite_report.hpp"

#include <ostream>

#include <fmt/format.h>
#include <fmt/ostream.h>

#include "core/io/report_writer.hpp"
#include "reports/summary_table.hpp"
#include "reports/sweep_aggregates.hpp"

namespace ctrlbench::cli {

nlohmann::json complete_report(const nlohmann::json& header,
                               const std::map<std::size_t, nlohmann::json>& entries) {
  std::vector<nlohmann::json> ordered;
  ordered.reserve(entries.size());
  for (const auto& [index, entry] : entries) ordered.push_back(entry);
  nlohmann::json report = build_report(header, ordered);
  if (report.contains("sweeps")) report["aggregates"] = sweep_aggregates(report);
  return report;
}

void print_report_summary(const nlohmann::json& report, const std::filesystem::path& directory,
                          std::ostream& out) {
  print_summary_table(report, out);
  print_aggregate_table(report, out);
  print_bound_summary(report, out);
  fmt::print(out, "\nreport: {}\n", (directory / "report.json").string());
  if (std::filesystem::exists(directory / "runs")) {
    fmt::print(out, "time series: {}\n", (directory / "runs").string());
  }
}

}  // namespace ctrlbench::cli
