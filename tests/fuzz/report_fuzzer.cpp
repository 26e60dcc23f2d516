// libFuzzer target: report text through what `ctrlbench table` and `ctrlbench diff` do with it:
// the validating reader (parse_report_text), then a table of every row kind in every format, and
// a comparison of the report with itself. Any input must end in output or an InputError whose
// line lies in the text; another exception (a JSON type_error the reader let through), a crash,
// a sanitizer report or a hang is a finding. A table must hold no control character but the
// newlines that end its lines.
//   ./build-fuzz/tests/ctrlbench_report_fuzzer -max_total_time=60 CORPUS tests/data
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/error.hpp"
#include "reports/comparison_table.hpp"
#include "core/metrics/metric_columns.hpp"
#include "reports/report_diff.hpp"
#include "reports/report_file.hpp"
#include "reports/table_formats.hpp"

namespace {

void require_printable(const std::string& text) {
  for (const char ch : text) {
    const auto byte = static_cast<unsigned char>(ch);
    if ((byte < 0x20 && ch != '\n') || byte == 0x7f) __builtin_trap();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace ctrlbench;
  const std::string text(reinterpret_cast<const char*>(data), size);
  nlohmann::json report;
  try {
    report = parse_report_text(text, "fuzz.json");
  } catch (const InputError& error) {
    const auto lines = 1 + std::count(text.begin(), text.end(), '\n');
    if (error.line() < 0 || error.line() > lines) __builtin_trap();
    return 0;
  }
  static const auto metrics =
      parse_metric_columns(default_metric_list() +
                               ",settling_time@0.05,rms_error,max_abs_error_steady,rms_torque,"
                               "total_variation,iae,ise,itae,mechanical_work,fraction_at_limit",
                           "--metrics");
  for (const TableRows rows : {TableRows::kRuns, TableRows::kControllers, TableRows::kGroups}) {
    const ComparisonTable table = build_comparison_table(report, metrics, rows);
    for (const TableFormat format : {TableFormat::kMarkdown, TableFormat::kCsv, TableFormat::kLatex,
                                     TableFormat::kJson, TableFormat::kHtml}) {
      require_printable(render_table(table, format));
    }
  }
  require_printable(render_diff(diff_reports(report, report, metrics, 0.05), 0.05));
  return 0;
}
