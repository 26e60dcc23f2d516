// The metric declarations against what depends on them: docs/metrics.md and docs/tables.md name
// every metric and column with its unit, a run and its report hold exactly the declared metrics,
// a column name resolves to its declaration, and `diff` judges "worse" by the declared direction.
#include <catch2/catch.hpp>

#include <algorithm>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "core/execute/run_executor.hpp"
#include "core/metrics/metric_declarations.hpp"
#include "core/report/report_writer.hpp"
#include "core/suite/suite.hpp"
#include "core/metrics/metric_columns.hpp"
#include "reports/report_diff.hpp"
#include "support/test_paths.hpp"

using namespace ctrlbench;
using Json = nlohmann::json;

namespace {

/// The cells of a Markdown table row, trimmed, with "\|" read as "|"; empty for a line that is
/// not a row.
std::vector<std::string> row_cells(const std::string& line) {
  if (line.rfind("| ", 0) != 0) return {};
  std::vector<std::string> cells;
  std::string cell;
  for (std::size_t k = 1; k < line.size(); ++k) {
    if (line[k] == '\\' && k + 1 < line.size() && line[k + 1] == '|') {
      cell += '|';
      ++k;
    } else if (line[k] == '|') {
      const auto first = cell.find_first_not_of(' ');
      const auto last = cell.find_last_not_of(' ');
      cells.push_back(first == std::string::npos ? "" : cell.substr(first, last - first + 1));
      cell.clear();
    } else {
      cell += line[k];
    }
  }
  return cells;
}

/// The names in backticks of a cell: "`a`, `b`" gives {a, b}.
std::set<std::string> quoted_names(const std::string& cell) {
  std::set<std::string> names;
  for (auto open = cell.find('`'); open != std::string::npos; open = cell.find('`', open + 1)) {
    const auto close = cell.find('`', open + 1);
    if (close == std::string::npos) break;
    names.insert(cell.substr(open + 1, close - open - 1));
    open = close;
  }
  return names;
}

/// The rows of the first Markdown table after `heading`, by the backticked name of their first
/// cell.
std::map<std::string, std::vector<std::string>> table_after(const std::string& doc,
                                                            const std::string& heading) {
  std::map<std::string, std::vector<std::string>> rows;
  const auto at = doc.find(heading);
  if (at == std::string::npos) return rows;
  std::size_t line_start = doc.find("\n|", at);
  while (line_start != std::string::npos && doc.compare(line_start, 2, "\n|") == 0) {
    const auto line_end = doc.find('\n', line_start + 1);
    const auto cells = row_cells(doc.substr(line_start + 1, line_end - line_start - 1));
    const auto names = cells.empty() ? std::set<std::string>{} : quoted_names(cells[0]);
    if (names.size() == 1) rows[*names.begin()] = cells;
    line_start = line_end;
  }
  return rows;
}

std::set<std::string> declared_names() {
  std::set<std::string> names;
  for (const auto& metric : metric_declarations()) names.insert(metric.name);
  return names;
}

std::set<std::string> keys_of(const Json& object) {
  std::set<std::string> keys;
  for (const auto& [key, value] : object.items()) keys.insert(key);
  return keys;
}

/// A half-second PD run on the paper arm whose torque limit it reaches, with a steady window
/// inside the horizon, so that every metric has a value.
const Suite& tiny_suite() {
  static const Suite suite = [] {
    const Json run = {{"id", "tiny"},
                      {"controller", {{"type", "pd"}}},
                      {"initial_state", {{"q", {1.0, 1.0}}}},
                      {"actuator", {{"torque_limit", 5}}},
                      {"metrics", {{"steady_window_start", 0.25}}},
                      {"horizon", 0.5}};
    return parse_suite({{"name", "tiny"}, {"runs", {run}}}, "inline.json");
  }();
  return suite;
}

const RunResult& tiny_run() {
  static const RunResult result = execute_run(tiny_suite().runs.at(0));
  return result;
}

Json one_run_report(const Json& metrics) {
  return {{"runs", {{{"id", "a"}, {"status", "ok"}, {"metrics", metrics}}}}};
}

}  // namespace

TEST_CASE("metric declarations: docs/metrics.md lists every metric with its unit and direction",
          "[metrics][docs]") {
  const std::string doc = test::file_text(test::source_path("docs/metrics.md"));
  const auto rows = table_after(doc, "## The metrics of a run");
  REQUIRE(!rows.empty());
  for (const auto& metric : metric_declarations()) {
    INFO("metric " << metric.name << ": docs/metrics.md, 'The metrics of a run', needs the row "
                   << "| `" << metric.name << "` | " << metric.unit << " | "
                   << direction_name(metric.direction) << " | (its columns) |");
    const auto row = rows.find(metric.name);
    REQUIRE(row != rows.end());
    REQUIRE(row->second.size() >= 4);
    CHECK(row->second[1] == metric.unit);
    CHECK(row->second[2] == direction_name(metric.direction));
    std::set<std::string> columns;
    for (const auto& c : metric.columns) {
      columns.insert(c.parameter.empty() ? c.name : c.name + "@" + c.parameter);
    }
    CHECK(quoted_names(row->second[3]) == columns);
  }
  for (const auto& [name, cells] : rows) {
    INFO("docs/metrics.md lists '" << name << "', which core/metrics declares nowhere");
    CHECK(find_metric(name) != nullptr);
  }
}

TEST_CASE("metric declarations: docs/tables.md gives every column its label and unit",
          "[table][docs]") {
  const std::string doc = test::file_text(test::source_path("docs/tables.md"));
  const auto rows = table_after(doc, "| name | column | unit |");
  REQUIRE(!rows.empty());
  for (const auto& metric : metric_declarations()) {
    for (const auto& c : metric.columns) {
      const std::string name = c.parameter.empty() ? c.name : c.name + "@" + c.parameter;
      const std::string label = c.parameter.empty() ? c.label : c.label + "@" + c.parameter;
      const std::string unit = c.unit.value_or(metric.unit);
      INFO("column " << name << ": docs/tables.md needs the row | `" << name << "` | " << label
                     << " | " << unit << " | ... |");
      const auto row = rows.find(name);
      REQUIRE(row != rows.end());
      REQUIRE(row->second.size() >= 3);
      CHECK(row->second[1] == label);
      CHECK(row->second[2] == unit);
    }
  }
  const auto names = metric_column_names();
  for (const auto& [name, cells] : rows) {
    INFO("docs/tables.md lists the column '" << name << "', which no metric declares");
    CHECK(std::find(names.begin(), names.end(), name) != names.end());
  }
}

TEST_CASE("metric declarations: a run and its report hold exactly the declared metrics",
          "[metrics][report]") {
  const RunResult& run = tiny_run();
  INFO(run.error << run.outcome.reason);
  REQUIRE(run.status == RunStatus::kOk);
  CHECK(keys_of(run.metrics) == declared_names());
  CHECK(run.metrics.at("saturation").is_object());  // the limit was reached: not null

  const Suite& suite = tiny_suite();
  const Json report =
      build_report(results_header(suite, Json(), 1), {run_entry(suite.runs.at(0), run, false)});
  const Json& definitions = report.at("metric_definitions");
  CHECK(keys_of(definitions) == declared_names());
  CHECK(keys_of(report.at("runs").at(0).at("metrics")) == keys_of(definitions));
  for (const auto& metric : metric_declarations()) {
    INFO(metric.name);
    CHECK(definitions.at(metric.name) == metric.definition);
  }
  // Every column finds its number where its metric's computation put it.
  for (const auto& name : metric_column_names()) {
    const std::string written = name == "settling_time@BAND" ? "settling_time@0.01" : name;
    INFO(written);
    CHECK(metric_column(written, "--metrics").read(run.metrics).kind !=
          MetricValue::Kind::kMissing);
  }
}

TEST_CASE("metric declarations: a column name resolves once to its label, unit and reader",
          "[metrics][table]") {
  const MetricColumn ts = metric_column("settling_time@0.001", "objective");
  CHECK(ts.metric == "settling_time");
  CHECK(ts.label == "Ts@0.001");
  CHECK(ts.unit == "s");
  CHECK(ts.is_settling_time);
  CHECK(ts.direction == MetricDirection::kLowerIsBetter);
  const Json metrics = {
      {"settling_time", {{{"band", 0.01}, {"max", 1.5}}, {{"band", 0.001}, {"max", nullptr}}}},
      {"itae", 2.5},
      {"saturation", nullptr}};
  CHECK(ts.read(metrics).kind == MetricValue::Kind::kUnsettled);
  CHECK(!ts.read(metrics).number());
  CHECK(read_metric("settling_time@0.01", metrics).number() == 1.5);
  CHECK(read_metric("itae", metrics).number() == 2.5);
  CHECK(read_metric("peak_torque", metrics).kind == MetricValue::Kind::kMissing);
  // docs/tables.md: fraction_at_limit is 0 without a limit.
  CHECK(read_metric("fraction_at_limit", metrics).number() == 0.0);
  CHECK(metric_column("fraction_at_limit", "x").unit.empty());
  CHECK(metric_column("torque_energy", "x").unit == "N^2 m^2 s");

  CHECK(!find_metric_column("settling_time"));
  CHECK(!find_metric_column("settling_time@-1"));
  CHECK(!find_metric_column("initial_error"));  // no table column reads it
  CHECK(find_metric_column("mechanical_work")->label == "mechanical work");
  CHECK_THROWS_WITH(metric_column("mechanical_wrok", "objective"),
                    Catch::Contains("objective: unknown metric 'mechanical_wrok'") &&
                        Catch::Contains("did you mean 'mechanical_work'"));
  CHECK_THROWS_WITH(read_metric("settling_time@0", metrics),
                    Catch::Contains("must be a number > 0, as in settling_time@0.01"));
  // The default of docs/tables.md.
  CHECK(default_metric_list() == "settling_time@0.01,rms_error_steady,peak_torque,torque_energy");
}

TEST_CASE("metric declarations: diff takes which way is worse from the declaration",
          "[diff][metrics]") {
  const Json old_report = one_run_report({{"peak_torque", {{"max", 10.0}}}});
  const Json higher = one_run_report({{"peak_torque", {{"max", 11.0}}}});
  const Json lower = one_run_report({{"peak_torque", {{"max", 9.0}}}});

  // Every column judges by its metric's declared direction.
  for (const auto& name : metric_column_names()) {
    const std::string written = name == "settling_time@BAND" ? "settling_time@0.01" : name;
    const MetricColumn column = metric_column(written, "--metrics");
    INFO(written);
    CHECK(column.direction == find_metric(column.metric)->direction);
  }

  MetricColumn peak = metric_column("peak_torque", "--metrics");
  REQUIRE(find_metric("peak_torque")->direction == MetricDirection::kLowerIsBetter);
  ReportDiff grew = diff_reports(old_report, higher, {peak}, 0.05);
  REQUIRE(grew.changes.size() == 1);
  CHECK(grew.changes[0].verdict == "WORSE");
  CHECK(grew.regressions == 1);
  ReportDiff fell = diff_reports(old_report, lower, {peak}, 0.05);
  REQUIRE(fell.changes.size() == 1);
  CHECK(fell.changes[0].verdict == "better");
  CHECK(fell.regressions == 0);

  // A metric better when higher: the same changes, judged the other way.
  peak.direction = MetricDirection::kHigherIsBetter;
  grew = diff_reports(old_report, higher, {peak}, 0.05);
  REQUIRE(grew.changes.size() == 1);
  CHECK(grew.changes[0].verdict == "better");
  CHECK(grew.regressions == 0);
  fell = diff_reports(old_report, lower, {peak}, 0.05);
  REQUIRE(fell.changes.size() == 1);
  CHECK(fell.changes[0].verdict == "WORSE");
  CHECK(fell.regressions == 1);
  CHECK(diff_reports(old_report, lower, {peak}, 0.2).regressions == 0);  // -10 % within 20 %
}
