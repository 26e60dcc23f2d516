#include "reports/report_file.hpp"

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/files/text_file.hpp"
#include "core/json/json_line_map.hpp"
#include "core/json/json_reader.hpp"
#include "core/report/report_shape.hpp"

namespace ctrlbench {

nlohmann::json parse_report_text(const std::string& text, const std::string& file) {
  nlohmann::json report;
  try {
    report = parse_json_text(text, file);
  } catch (const InputError& error) {
    // Reports are written whole or not at all; a broken one was cut short or edited by hand.
    throw InputError(file, "",
                     "not a complete ctrlbench report (truncated or malformed): " + error.detail(),
                     error.line());
  }
  const JsonLineMap lines(text);
  const auto fail = [&](const std::string& path, const std::string& detail) {
    return InputError(file, path, detail, lines.line_of(path));
  };
  if (!report.is_object() || !report.contains("schema") ||
      report.at("schema") != "ctrlbench.report") {
    throw fail("schema", "not a ctrlbench report (expected \"schema\": \"ctrlbench.report\")");
  }
  const auto version = report.find("schema_version");
  if (version == report.end() || !version->is_number_integer() || *version != 1) {
    throw fail("schema_version",
               fmt::format("report schema version {}; this ctrlbench reads version 1",
                           version == report.end() ? std::string("missing") : version->dump()));
  }
  if (const auto problem = report_shape().check(report, "")) {
    throw fail(problem->path, problem->detail);
  }
  return report;
}

nlohmann::json load_report(const std::filesystem::path& file) {
  return parse_report_text(read_text_file(file, FileKind::kReport), file.string());
}

}  // namespace ctrlbench
