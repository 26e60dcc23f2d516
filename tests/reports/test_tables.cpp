// Comparison tables and report comparison on a small hand-written report whose every expected
// cell was worked out by hand: rounding to four significant digits, the best value per column,
// "unsettled" and "diverged" kept as such, and the per-controller aggregation (mean over the runs
// with a value, worst case, fraction settled).
#include <catch2/catch.hpp>

#include <sstream>

#include "core/error.hpp"
#include "core/files/text_file.hpp"
#include "reports/comparison_table.hpp"
#include "reports/report_diff.hpp"
#include "reports/report_file.hpp"
#include "reports/table_formats.hpp"
#include "support/test_paths.hpp"

using namespace ctrlbench;

namespace {

nlohmann::json small_report() { return load_report(test::data_path("small_report.json")); }

std::string table(TableRows rows, TableFormat format) {
  return render_table(
      build_comparison_table(small_report(),
                             parse_metric_columns(default_metric_list(), "--metrics"), rows),
      format);
}

std::vector<std::vector<std::string>> parse_csv(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::stringstream in(text);
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> fields;
    std::string field;
    bool quoted = false;
    for (std::size_t i = 0; i < line.size(); ++i) {
      const char ch = line[i];
      if (quoted && ch == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        field += '"';
        ++i;
      } else if (ch == '"') {
        quoted = !quoted;
      } else if (ch == ',' && !quoted) {
        fields.push_back(field);
        field.clear();
      } else {
        field += ch;
      }
    }
    fields.push_back(field);
    rows.push_back(fields);
  }
  return rows;
}

}  // namespace

TEST_CASE("table: rows are runs, in Markdown", "[table]") {
  CHECK(table(TableRows::kRuns, TableFormat::kMarkdown) ==
        "| run | controller | status | Ts@0.01 [s] | steady RMS e, worst joint [rad] | "
        "peak \\|u\\| [N m] | torque energy [N^2 m^2 s] |\n"
        "| :--- | :--- | :--- | ---: | ---: | ---: | ---: |\n"
        "| a-1 | pd | ok | 1.500 | 0.002000 | **10.00** | 100.0 |\n"
        "| a-2 | pd | ok | unsettled | 0.004000 | 20.00 | 300.0 |\n"
        "| b-1 | smc | ok | **0.5000** | **5.000e-04** | 30.00 | **50.00** |\n"
        "| b-2 | smc | diverged | - | - | - | - |\n");
}

TEST_CASE("table: rows are controllers, runs aggregated", "[table]") {
  // pd: Ts mean over its one settled run, worst unsettled, 1/2 settled; smc: one run diverged,
  // so every worst case is "diverged" and the means are over b-1 alone.
  CHECK(table(TableRows::kControllers, TableFormat::kMarkdown) ==
        "| controller | runs | finished | Ts@0.01 mean [s] | Ts@0.01 worst [s] | Ts@0.01 settled | "
        "steady RMS e, worst joint mean [rad] | steady RMS e, worst joint worst [rad] | "
        "peak \\|u\\| mean [N m] | peak \\|u\\| worst [N m] | torque energy mean [N^2 m^2 s] | "
        "torque energy worst [N^2 m^2 s] |\n"
        "| :--- | :--- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n"
        "| pd | 2 | **2/2** | 1.500 | unsettled | **1/2** | 0.003000 | **0.004000** | **15.00** | "
        "**20.00** | 200.0 | **300.0** |\n"
        "| smc | 2 | 1/2 | **0.5000** | diverged | **1/2** | **5.000e-04** | diverged | 30.00 | "
        "diverged | **50.00** | diverged |\n"
        "\nRows merge these runs: pd: a-1, a-2; smc: b-1, b-2.\n");
}

TEST_CASE("table: CSV text", "[table]") {
  CHECK(table(TableRows::kRuns, TableFormat::kCsv) ==
        "run,controller,status,Ts@0.01 [s],\"steady RMS e, worst joint [rad]\",peak |u| [N m],"
        "torque energy [N^2 m^2 s]\n"
        "a-1,pd,ok,1.5,0.002,10,100\n"
        "a-2,pd,ok,unsettled,0.0040000000000000001,20,300\n"
        "b-1,smc,ok,0.5,0.00050000000000000001,30,50\n"
        "b-2,smc,diverged,-,-,-,-\n");
}

TEST_CASE("table: CSV carries full precision and reads back to the report's values", "[table]") {
  const auto rows = parse_csv(table(TableRows::kRuns, TableFormat::kCsv));
  REQUIRE(rows.size() == 5);
  CHECK(rows[0][5] == "peak |u| [N m]");
  const nlohmann::json report = small_report();
  for (std::size_t r = 0; r < 3; ++r) {
    const auto& m = report["runs"][r]["metrics"];
    CHECK(rows[r + 1][0] == report["runs"][r]["id"].get<std::string>());
    if (m["settling_time"][0]["max"].is_null()) {
      CHECK(rows[r + 1][3] == "unsettled");
    } else {
      CHECK(std::stod(rows[r + 1][3]) == m["settling_time"][0]["max"].get<double>());
    }
    CHECK(std::stod(rows[r + 1][5]) == m["peak_torque"]["max"].get<double>());
    CHECK(std::stod(rows[r + 1][6]) == m["torque_energy"]["total"].get<double>());
  }
  CHECK(rows[4][2] == "diverged");
}

TEST_CASE("table: LaTeX is a booktabs tabular with one cell per column in every row", "[table]") {
  const std::string latex = table(TableRows::kRuns, TableFormat::kLatex);
  std::stringstream in(latex);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  REQUIRE(lines.size() == 10);
  CHECK(lines[0] == "\\begin{tabular}{lllrrrr}");
  CHECK(lines[1] == "\\toprule");
  CHECK(lines[3] == "\\midrule");
  CHECK(lines[8] == "\\bottomrule");
  CHECK(lines[9] == "\\end{tabular}");
  CHECK(lines[2] ==
        "run & controller & status & Ts@0.01 [s] & steady RMS e, worst joint [rad] & peak $|$u$|$ "
        "[N\\,m] & torque energy [N\\textsuperscript{2}\\,m\\textsuperscript{2}\\,s] \\\\");
  CHECK(lines[6] ==
        "b-1 & smc & ok & \\textbf{0.5000} & \\textbf{5.000e-04} & 30.00 & "
        "\\textbf{50.00} \\\\");
  for (std::size_t i = 4; i < 8; ++i) {
    std::size_t ampersands = 0;
    for (std::size_t k = 0; k < lines[i].size(); ++k) {
      if (lines[i][k] == '&' && (k == 0 || lines[i][k - 1] != '\\')) ++ampersands;
    }
    CHECK(ampersands == 6);
  }
}

TEST_CASE("table: the LaTeX document wraps the tabular with what it needs", "[table]") {
  const std::string tabular = table(TableRows::kRuns, TableFormat::kLatex);
  const std::string document = latex_document(tabular);
  CHECK(document.rfind("\\documentclass{article}\n\\usepackage{booktabs}\n", 0) == 0);
  const auto body = document.find("\\begin{document}");
  REQUIRE(body != std::string::npos);
  CHECK(document.find(tabular) > body);
  CHECK(document.substr(document.size() - 15) == "\\end{document}\n");
}

TEST_CASE("table: metric names are checked", "[table]") {
  CHECK_THROWS_WITH(parse_metric_columns("peak_torqe", "--metrics"),
                    Catch::Contains("--metrics: unknown metric 'peak_torqe'") &&
                        Catch::Contains("did you mean 'peak_torque'"));
  CHECK_THROWS_WITH(parse_metric_columns("settling_time@fast", "--metrics"),
                    Catch::Contains("must be a number > 0"));
  CHECK(parse_metric_columns("settling_time@0.001,iae", "--metrics")[0].label == "Ts@0.001");
}

TEST_CASE("diff: identical reports pass, an injected regression fails", "[table][diff]") {
  const nlohmann::json old_report = small_report();
  const auto metrics = parse_metric_columns(default_metric_list(), "--metrics");
  CHECK(diff_reports(old_report, old_report, metrics, 0.05).regressions == 0);

  nlohmann::json worse = old_report;
  worse["runs"][0]["metrics"]["peak_torque"]["max"] = 11.0;  // +10 %
  ReportDiff d = diff_reports(old_report, worse, metrics, 0.05);
  REQUIRE(d.changes.size() == 1);
  CHECK(d.changes[0].run == "a-1");
  CHECK(d.changes[0].metric == "peak_torque");
  CHECK(d.changes[0].relative_change == Approx(0.1));
  CHECK(d.regressions == 1);
  CHECK_THAT(render_diff(d, 0.05),
             Catch::Contains("| a-1 | peak_torque | 10.00 | 11.00 | +10.00 % | WORSE |") &&
                 Catch::Contains("1 regression(s) beyond 5 %"));
  CHECK(diff_reports(old_report, worse, metrics, 0.2).regressions == 0);

  nlohmann::json better = old_report;
  better["runs"][0]["metrics"]["peak_torque"]["max"] = 5.0;
  CHECK(diff_reports(old_report, better, metrics, 0.0).regressions == 0);

  nlohmann::json unsettled = old_report;
  unsettled["runs"][2]["metrics"]["settling_time"][0]["max"] = nullptr;
  CHECK(diff_reports(old_report, unsettled, metrics, 0.05).regressions == 1);

  nlohmann::json diverged = old_report;
  diverged["runs"][0]["status"] = "diverged";
  diverged["runs"][0]["metrics"] = nullptr;
  CHECK(diff_reports(old_report, diverged, metrics, 0.05).regressions == 1);

  nlohmann::json missing = old_report;
  missing["runs"].erase(1);
  d = diff_reports(old_report, missing, metrics, 0.05);
  CHECK(d.only_in_old == std::vector<std::string>{"a-2"});
  CHECK(d.regressions == 1);
}

TEST_CASE("report files: malformed or foreign files get a clear error", "[table]") {
  CHECK_THROWS_WITH(load_report("/nonexistent/report.json"),
                    Catch::Contains("/nonexistent/report.json"));
  CHECK_THROWS_WITH(load_report(test::data_path("malformed.json")),
                    Catch::Contains("malformed JSON"));
  // A suite file is JSON, but not a report.
  CHECK_THROWS_WITH(load_report(test::data_path("diverging.json")),
                    Catch::Contains("not a ctrlbench report"));
  const auto dir = test::scratch_directory("reports");
  write_file_atomically(dir / "v2.json", [](std::ostream& out) {
    out << R"({"schema": "ctrlbench.report", "schema_version": 2, "runs": []})";
  });
  CHECK_THROWS_WITH(load_report(dir / "v2.json"),
                    Catch::Contains("schema_version") && Catch::Contains("reads version 1"));
  write_file_atomically(dir / "bad_run.json", [](std::ostream& out) {
    out << R"({"schema": "ctrlbench.report", "schema_version": 1, "runs": [{"id": "x"}]})";
  });
  CHECK_THROWS_WITH(load_report(dir / "bad_run.json"), Catch::Contains("runs[0]"));
}

TEST_CASE("table: a higher-is-better metric marks its largest value and its worst is the least",
          "[table]") {
  // Three hand-made runs of two controllers with a made-up "margin" (higher is better), and
  // the same numbers as a lower-is-better "cost".
  const nlohmann::json report = {{"runs",
                                  {{{"id", "a1"},
                                    {"controller", {{"type", "a"}}},
                                    {"status", "ok"},
                                    {"metrics", {{"margin", 2.0}, {"cost", 2.0}}}},
                                   {{"id", "a2"},
                                    {"controller", {{"type", "a"}}},
                                    {"status", "ok"},
                                    {"metrics", {{"margin", 6.0}, {"cost", 6.0}}}},
                                   {{"id", "b1"},
                                    {"controller", {{"type", "b"}}},
                                    {"status", "ok"},
                                    {"metrics", {{"margin", 3.0}, {"cost", 3.0}}}}}}};
  const auto column = [](const std::string& name, MetricDirection direction) {
    MetricColumn c;
    c.name = c.metric = c.label = name;
    c.direction = direction;
    c.read = [name](const nlohmann::json& metrics) {
      return MetricValue{MetricValue::Kind::kValue, metrics.at(name).get<double>()};
    };
    return c;
  };
  const std::vector<MetricColumn> metrics = {column("margin", MetricDirection::kHigherIsBetter),
                                             column("cost", MetricDirection::kLowerIsBetter)};

  const ComparisonTable by_run = build_comparison_table(report, metrics, TableRows::kRuns);
  // Columns: run, controller, status, margin, cost.
  CHECK(by_run.rows[1][3].best);  // margin 6 is the best margin
  CHECK_FALSE(by_run.rows[0][3].best);
  CHECK(by_run.rows[0][4].best);  // cost 2 is the best cost

  const ComparisonTable by_controller =
      build_comparison_table(report, metrics, TableRows::kControllers);
  // Columns: controller, runs, finished, margin mean, margin worst, cost mean, cost worst.
  REQUIRE(by_controller.rows.size() == 2);
  CHECK(by_controller.rows[0][3].value == Approx(4.0));  // mean of 2 and 6
  CHECK(by_controller.rows[0][4].value == Approx(2.0));  // worst margin: the least
  CHECK(by_controller.rows[0][6].value == Approx(6.0));  // worst cost: the most
  CHECK(by_controller.rows[0][3].best);                  // mean margin 4 > 3
  CHECK(by_controller.rows[1][4].best);                  // worst margin 3 > 2
  CHECK(by_controller.rows[1][6].best);                  // worst cost 3 < 6
}

TEST_CASE("tables: runs of one controller with other parameters are kept apart by group",
          "[tables]") {
  // small_report.json's two pd runs, given other gains and groups of their own.
  nlohmann::json report = small_report();
  report["runs"][0]["controller"]["params"] = {{"kp", 20.0}};
  report["runs"][1]["controller"]["params"] = {{"kp", 200.0}};
  report["runs"][0]["group"] = "pd-soft";
  report["runs"][1]["group"] = "pd-stiff";
  const auto metrics = parse_metric_columns("peak_torque", "--metrics");
  // By controller: one pd row, and the legend lists what it merged and warns.
  const ComparisonTable controllers =
      build_comparison_table(report, metrics, TableRows::kControllers);
  REQUIRE(controllers.rows.size() == 2);
  CHECK(controllers.legend.find("pd: a-1, a-2") != std::string::npos);
  CHECK(controllers.legend.find("smc: b-1, b-2") != std::string::npos);
  CHECK(controllers.legend.find("pd merges runs with different controller parameters") !=
        std::string::npos);
  CHECK(controllers.legend.find("smc merges") == std::string::npos);
  // By group (no sweeps): each pd run its own row with its own peak; the smc runs, without a
  // group, under their controller's name.
  const ComparisonTable groups = build_comparison_table(report, metrics, TableRows::kGroups);
  REQUIRE(groups.rows.size() == 3);
  CHECK(groups.rows[0][0].text == "pd-soft");
  CHECK(groups.rows[1][0].text == "pd-stiff");
  CHECK(groups.rows[2][0].text == "smc");
  for (int k = 0; k < 2; ++k) {
    const double peak = report["runs"][k]["metrics"]["peak_torque"]["max"].get<double>();
    CHECK(groups.rows[static_cast<std::size_t>(k)][3].value == peak);  // the mean of one run
    CHECK(groups.rows[static_cast<std::size_t>(k)][4].value == peak);  // and its worst
  }
  CHECK(groups.legend.find("different controller parameters") == std::string::npos);
}
