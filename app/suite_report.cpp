#include "app/suite_report.hpp"

#include <ostream>
#include <set>

#include <fmt/format.h>
#include <fmt/ostream.h>

#include "core/run/file_output.hpp"
#include "core/run/run_api.hpp"
#include "core/support/printable_text.hpp"
#include "reports/summary_table.hpp"

namespace ctrlbench::cli {

void require_outputs_in_place(const ResultsLog& log, const std::filesystem::path& directory,
                              const std::map<std::size_t, nlohmann::json>& entries,
                              bool with_report) {
  log.require_still_in_place();
  // The CSVs this process wrote; those of the records a --resume found are not checked again.
  std::set<std::size_t> earlier;
  for (const auto& record : log.previous_records()) {
    earlier.insert(record.at("index").get<std::size_t>());
  }
  std::error_code ec;
  for (const auto& [index, entry] : entries) {
    if (earlier.count(index) > 0) continue;
    const nlohmann::json csv = entry.value("timeseries", nlohmann::json());
    if (!csv.is_string()) continue;
    const auto file = directory / csv.get<std::string>();
    if (!std::filesystem::is_regular_file(file, ec)) {
      throw std::runtime_error(
          fmt::format("{}: the time series of run {} is missing: it was removed after it was "
                      "written",
                      file.string(), printable(entry.at("id").get<std::string>())));
    }
  }
  if (with_report && !std::filesystem::is_regular_file(directory / "report.json", ec)) {
    throw std::runtime_error(
        fmt::format("{}: the report is missing: it was removed as it was "
                    "written",
                    (directory / "report.json").string()));
  }
}

nlohmann::json complete_report(const nlohmann::json& header,
                               const std::map<std::size_t, nlohmann::json>& entries) {
  std::vector<nlohmann::json> ordered;
  ordered.reserve(entries.size());
  for (const auto& [index, entry] : entries) ordered.push_back(entry);
  return report_with_aggregates(header, ordered);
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
