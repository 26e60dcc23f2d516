// Paired statistics on a report (core/analysis/paired_comparison.hpp): runs are paired by case, and
// unsettled and failed runs are ranked as documented (docs/statistics.md, Censoring): an
// unsettled settling time counts as the horizon, a run that did not finish as +infinity, and two
// failed runs tie. Checked against differences written out by hand for a synthetic report.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "app/app.hpp"
#include "core/metrics/metric_columns.hpp"
#include "reports/paired_comparison_table.hpp"
#include "support/cli_command.hpp"
#include "support/test_paths.hpp"

using namespace ctrlbench;
using Json = nlohmann::json;

namespace {

/// A sweep run of `type` at sample `sample`: its ITAE and its settling time at 0.01 (null:
/// unsettled), or a status other than ok.
Json sweep_run(const std::string& type, int sample, double itae, Json settling,
               const std::string& status = "ok") {
  Json run = {
      {"id", fmt::format("mc.{}.s{}", type, sample)},
      {"controller", {{"type", type}}},
      {"status", status},
      {"horizon", 10.0},
      {"sweep", {{"id", "mc"}, {"sample", sample}, {"point", {{"controller.type", type}}}}}};
  run["metrics"] = status == "ok" ? Json{{"itae", itae},
                                         {"settling_time", {{{"band", 0.01}, {"max", settling}}}}}
                                  : Json();
  return run;
}

PairedComparisonOptions options_for(const std::string& metrics) {
  PairedComparisonOptions options;
  options.baseline = "base";
  options.metrics = parse_metric_columns(metrics, "--metrics");
  options.resamples = 1000;
  return options;
}

}  // namespace

TEST_CASE("paired comparison: unsettled runs count at the horizon, failed ones behind everything",
          "[statistics][reports]") {
  Json report = {{"runs", Json::array()}};
  auto& runs = report["runs"];
  // Sample: baseline (itae, Ts) | other (itae, Ts)
  runs.push_back(sweep_run("base", 0, 1.0, 2.0));
  runs.push_back(sweep_run("other", 0, 0.5, 1.5));  // d = -0.5, -0.5
  runs.push_back(sweep_run("base", 1, 1.0, Json()));
  runs.push_back(sweep_run("other", 1, 2.0, 4.0));  // Ts: 4 - horizon 10 = -6 (censored)
  runs.push_back(sweep_run("base", 2, 1.0, 3.0));
  runs.push_back(sweep_run("other", 2, 0, Json(), "diverged"));  // +inf on both metrics
  runs.push_back(sweep_run("base", 3, 0, Json(), "error"));
  runs.push_back(sweep_run("other", 3, 0, Json(), "timeout"));  // both failed: a tie
  runs.push_back(sweep_run("base", 4, 1.0, Json()));
  runs.push_back(sweep_run("other", 4, 3.0, Json()));  // Ts: both unsettled, a tie
  // A run outside the sweep is not paired.
  runs.push_back({{"id", "alone"}, {"controller", {{"type", "other"}}}, {"status", "ok"}});

  const auto comparisons = paired_comparisons(report, options_for("itae,settling_time@0.01"));
  REQUIRE(comparisons.size() == 2);
  const PairedComparison& itae = comparisons[0];
  const PairedComparison& settling = comparisons[1];
  const double inf = std::numeric_limits<double>::infinity();
  CHECK(itae.pairs == 5);
  CHECK(itae.differences == std::vector<double>{-0.5, 1.0, inf, 0.0, 2.0});
  CHECK(itae.failed == 2);
  CHECK(itae.censored == 0);
  CHECK(itae.wins == 1);
  CHECK(itae.losses == 3);
  CHECK(itae.ties == 1);
  CHECK(itae.median_difference == 1.0);
  CHECK(settling.differences == std::vector<double>{-0.5, -6.0, inf, 0.0, 0.0});
  CHECK(settling.censored == 2);
  CHECK(settling.wins == 2);
  CHECK(settling.losses == 1);
  CHECK(settling.ties == 2);
  // The Wilcoxon test sees the failed run as the largest difference: ranks of 0.5, 6, inf.
  CHECK(settling.test.n == 3);
  CHECK(settling.test.w_plus == 3.0);
  CHECK(settling.test.w_minus == 3.0);
  // Holm over the two comparisons of the table.
  CHECK(itae.holm_p ==
        Approx(std::min(1.0, 2.0 * std::min(itae.test.p_value, settling.test.p_value)))
            .epsilon(1e-12)
            .margin(0.0));
  const ComparisonTable table = paired_comparison_table(comparisons, options_for("itae"));
  CHECK(table.rows.size() == 2);
  CHECK(table.marked_rows == std::vector<bool>{false, false});
  CHECK_THAT(table.legend, Catch::Contains("Holm-Bonferroni") && Catch::Contains("horizon"));
}

TEST_CASE("paired comparison: refused without a baseline, a sweep, or one run per case",
          "[statistics][reports]") {
  Json report = {{"runs", Json::array()}};
  report["runs"].push_back(sweep_run("base", 0, 1.0, 2.0));
  report["runs"].push_back(sweep_run("other", 0, 2.0, 2.0));
  auto options = options_for("itae");
  options.baseline = "nope";
  CHECK_THROWS_WITH(
      paired_comparisons(report, options),
      Catch::Contains("no sweep run of 'nope'") && Catch::Contains("allowed: base, other"));
  report["runs"].push_back(sweep_run("other", 0, 3.0, 2.0));
  CHECK_THROWS_WITH(paired_comparisons(report, options_for("itae")),
                    Catch::Contains("shares its case with another run of 'other'"));
}

TEST_CASE("ctrlbench compare: a sweep's controllers against a baseline, and table --baseline",
          "[statistics][cli]") {
  const auto dir = test::scratch_directory("compare-sweep") / "out";
  REQUIRE(test::ctrlbench_command(
              {"run", test::data_path("sweep_small.json").string(), "--out", dir.string(), "-q"})
              .code == cli::kSuccess);
  const std::string report = (dir / "report.json").string();
  // The differences, paired by sample straight from the report's runs: pd's ITAE minus aptbc's.
  std::ifstream in(report);
  const Json parsed = Json::parse(in);
  std::map<int, double> aptbc_itae, pd_itae;
  for (const Json& run : parsed["runs"]) {
    if (!run["sweep"].is_object()) continue;  // the suite's plain run
    auto& side = run["controller"]["type"] == "aptbc" ? aptbc_itae : pd_itae;
    side[run["sweep"]["sample"].get<int>()] = run["metrics"]["itae"].get<double>();
  }
  REQUIRE(aptbc_itae.size() == 20);
  std::vector<double> by_hand;
  for (const auto& [sample, itae] : pd_itae) by_hand.push_back(itae - aptbc_itae.at(sample));
  std::sort(by_hand.begin(), by_hand.end());
  PairedComparisonOptions options;
  options.baseline = "aptbc";
  options.metrics = parse_metric_columns("itae", "--metrics");
  options.resamples = 200;
  const auto direct = paired_comparisons(parsed, options);
  REQUIRE(direct.size() == 1);
  CHECK(direct[0].controller == "pd");
  CHECK(direct[0].pairs == 20);
  CHECK(direct[0].median_difference == Approx(0.5 * (by_hand[9] + by_hand[10])).epsilon(1e-15));
  CHECK(direct[0].wins + direct[0].losses + direct[0].ties == 20);
  CHECK(direct[0].wins == static_cast<std::size_t>(std::count_if(by_hand.begin(), by_hand.end(),
                                                                 [](double d) { return d < 0; })));
  // PD's ITAE is higher in every case, so the exact two-sided p-value is 2 / 2^20: only the
  // all-positive and all-negative sign patterns are as extreme. Both rows are then significant.
  REQUIRE(by_hand.front() > 0.0);
  CHECK(direct[0].test.p_value == Approx(std::ldexp(1.0, -19)).epsilon(1e-12));
  CHECK(direct[0].test.rank_biserial == 1.0);
  const auto compared = test::ctrlbench_command(
      {"compare", report, "--baseline", "aptbc", "--metric", "itae", "--metric", "peak_torque"});
  REQUIRE(compared.code == cli::kSuccess);
  CHECK_THAT(compared.out, Catch::Contains("| **pd** | **itae** | **20** |") &&
                               Catch::Contains("| **pd** | **peak_torque** | **20** |") &&
                               Catch::Contains("Paired against aptbc"));
  // The same table from `ctrlbench table --baseline`.
  const auto table = test::ctrlbench_command(
      {"table", report, "--baseline", "aptbc", "--metrics", "itae,peak_torque"});
  REQUIRE(table.code == cli::kSuccess);
  CHECK(table.out == compared.out);
  // LaTeX and HTML carry the legend too; JSON has the marked rows.
  for (const char* format : {"latex", "html", "json"}) {
    const auto other = test::ctrlbench_command(
        {"compare", report, "--baseline", "aptbc", "--metric", "itae", "--format", format});
    REQUIRE(other.code == cli::kSuccess);
    CHECK_THAT(other.out, Catch::Contains("Holm-Bonferroni"));
  }
  const auto unknown =
      test::ctrlbench_command({"compare", report, "--baseline", "ptbc", "--metric", "itae"});
  CHECK(unknown.code == cli::kInvalidInput);
  CHECK_THAT(unknown.err, Catch::Contains("report.json: --baseline: no sweep run of 'ptbc' in the "
                                          "report; allowed: aptbc, pd"));
}

TEST_CASE("web page: a sweep's \"paired\" baseline puts the paired table on the page",
          "[statistics][cli]") {
  Json suite = Json::parse(test::file_text(test::data_path("sweep_small.json")));
  suite["sweeps"][0]["paired"] = {{"baseline", "aptbc"}, {"metrics", {"itae", "peak_torque"}}};
  const auto scratch = test::scratch_directory("paired-page");
  std::ofstream(scratch / "suite.json") << suite.dump(1);
  const auto dir = scratch / "out";
  REQUIRE(test::ctrlbench_command(
              {"run", (scratch / "suite.json").string(), "--out", dir.string(), "-q"})
              .code == cli::kSuccess);
  const std::string report = (dir / "report.json").string();
  // The report keeps the sweep's choice, and the page shows the table `compare` makes.
  CHECK(Json::parse(test::file_text(dir / "report.json"))["sweeps"][0]["paired"]["baseline"] ==
        "aptbc");
  const auto page = test::ctrlbench_command({"html", report});
  REQUIRE(page.code == cli::kSuccess);
  const auto table =
      test::ctrlbench_command({"compare", report, "--baseline", "aptbc", "--metric", "itae",
                               "--metric", "peak_torque", "--format", "html"});
  REQUIRE(table.code == cli::kSuccess);
  const std::string html = test::file_text(dir / "index.html");
  CHECK_THAT(html, Catch::Contains("Sweep mc: paired against aptbc"));
  CHECK_THAT(html, Catch::Contains(table.out));
}
