#include "reports/report_file.hpp"

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/io/json_reader.hpp"
#include "core/io/text_file.hpp"

namespace ctrlbench {

nlohmann::json load_report(const std::filesystem::path& file) {
  const std::string text = read_text_file(file);
  nlohmann::json report;
  try {
    report = parse_json_text(text, file.string());
  } catch (const InputError& error) {
    // Reports are written whole or not at all; a broken one was cut short or edited by hand.
    throw InputError(file.string(), "",
                     "not a complete ctrlbench report (truncated or malformed): " + error.detail());
  }
  if (!report.is_object() || report.value("schema", "") != "ctrlbench.report") {
    throw InputError(file.string(), "schema",
                     "not a ctrlbench report (expected \"schema\": \"ctrlbench.report\")");
  }
  if (!report.contains("schema_version") || !report.at("schema_version").is_number_integer() ||
      report.at("schema_version").get<long long>() != 1) {
    throw InputError(file.string(), "schema_version",
                     fmt::format("report schema version {}; this ctrlbench reads version 1",
                                 report.value("schema_version", nlohmann::json()).dump()));
  }
  if (!report.contains("runs") || !report.at("runs").is_array()) {
    throw InputError(file.string(), "runs", "the report has no runs array");
  }
  for (std::size_t i = 0; i < report.at("runs").size(); ++i) {
    const auto& run = report.at("runs")[i];
    if (!run.is_object() || !run.contains("id") || !run.contains("status") ||
        !run.contains("metrics") || !run.contains("controller")) {
      throw InputError(file.string(), fmt::format("runs[{}]", i),
                       "a run needs id, status, controller and metrics");
    }
  }
  return report;
}

}  // namespace ctrlbench
