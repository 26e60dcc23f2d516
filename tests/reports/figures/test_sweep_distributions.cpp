// The numbers behind a sweep's box plots and distribution charts, on a hand-written report
// whose every value is known: the runs of each group, read by the metric's column (the worst
// joint, the run's total), the failed and unsettled runs left out and counted; the default
// panels, and the tuned objective's metric added for the sweeps its gains ran on. Then `ctrlbench
// plot` of a tuning and of a report run with tuned gains.
#include <catch2/catch.hpp>

#include "core/analysis/box_summary.hpp"

#include <algorithm>
#include <regex>

#include "app/app.hpp"
#include "core/metrics/metric_columns.hpp"
#include "reports/figures/report_figures.hpp"
#include "reports/figures/sweep_distributions.hpp"
#include "reports/figures/sweep_figure_columns.hpp"
#include "support/cli_command.hpp"
#include "support/test_paths.hpp"

using namespace ctrlbench;
using Json = nlohmann::json;

namespace {

/// A finished run of sweep `sweep` with a settling time (null: never settled), peak torque,
/// ITAE and per-joint steady RMS errors.
Json finished_run(const std::string& id, const Json& settling, double peak, double itae,
                  std::vector<double> rms_steady) {
  return {{"id", id},
          {"status", "ok"},
          {"metrics",
           {{"settling_time", {{{"band", 0.01}, {"max", settling}}}},
            {"peak_torque", {{"max", peak}}},
            {"itae", itae},
            {"rms_error_steady", {{"per_joint", rms_steady}}}}}};
}

/// Two groups of the sweep "mc": pd (three runs, one diverged) and smc (two runs, one that
/// never settled).
Json sweep_report() {
  Json runs = Json::array();
  runs.push_back(finished_run("mc.pd.s0", 1.5, 40.0, 0.2, {1e-3, 4e-3}));
  runs.push_back(finished_run("mc.pd.s1", 2.5, 45.0, 0.4, {2e-3, 1e-3}));
  runs.push_back({{"id", "mc.pd.s2"}, {"status", "diverged"}, {"metrics", nullptr}});
  runs.push_back(finished_run("mc.smc.s0", 3.0, 30.0, 0.9, {5e-3, 5e-3}));
  runs.push_back(finished_run("mc.smc.s1", nullptr, 35.0, 1.1, {6e-3, 7e-3}));
  const Json groups = {{{"label", "pd"},
                        {"key", {{"controller.type", "pd"}}},
                        {"runs", 3},
                        {"run_ids", {"mc.pd.s0", "mc.pd.s1", "mc.pd.s2"}}},
                       {{"label", "smc"},
                        {"key", {{"controller.type", "smc"}}},
                        {"runs", 2},
                        {"run_ids", {"mc.smc.s0", "mc.smc.s1"}}}};
  return {{"runs", runs},
          {"aggregates",
           {{{"sweep", "mc"}, {"by", {"controller.type"}}, {"groups", groups}},
            // A second grouping of the same sweep is not drawn again.
            {{"sweep", "mc"}, {"by", Json::array()}, {"groups", Json::array()}}}}};
}

std::vector<std::string> column_names(const std::vector<MetricColumn>& columns) {
  std::vector<std::string> names;
  for (const auto& column : columns) names.push_back(column.name);
  return names;
}

/// The group of `label` in a distribution's boxes.
const BoxGroup& box_of(const MetricDistribution& distribution, const std::string& label) {
  for (const auto& box : distribution.boxes) {
    if (box.label == label) return box;
  }
  FAIL("no group " << label);
  throw std::logic_error("unreachable");
}

}  // namespace

TEST_CASE("sweep figures: each group's values as the tables read them, failures counted",
          "[reports][plot]") {
  const Json report = sweep_report();
  const RunsById runs = runs_by_id(report);
  const Json& grouping = report.at("aggregates")[0];
  const auto column = [](const std::string& name) {
    return parse_metric_columns(name, "--metrics").front();
  };
  // The diverged run has no value; the worst joint of the steady RMS error.
  const MetricDistribution peak = metric_distribution(grouping, runs, column("peak_torque"));
  REQUIRE(peak.boxes.size() == 2);
  CHECK(box_of(peak, "pd").values == std::vector<double>{40.0, 45.0});
  CHECK(box_of(peak, "pd").note == "1 diverged or failed");
  CHECK(box_of(peak, "smc").values == std::vector<double>{30.0, 35.0});
  CHECK(box_of(peak, "smc").note.empty());
  CHECK(peak.axis == "peak |u| [N m]");
  const MetricDistribution rms = metric_distribution(grouping, runs, column("rms_error_steady"));
  CHECK(box_of(rms, "pd").values == std::vector<double>{2e-3, 4e-3});
  CHECK(box_of(rms, "smc").values == std::vector<double>{5e-3, 7e-3});
  CHECK_THAT(metric_distribution(grouping, runs, column("itae")).axis,
             Catch::EndsWith("[rad s^2]"));
  // The run that never settled is left out of the box and counted as unsettled; its group's
  // distribution function stops at the fraction that settled, 1 of 2.
  const MetricDistribution settling =
      metric_distribution(grouping, runs, column("settling_time@0.01"));
  CHECK(box_of(settling, "pd").values == std::vector<double>{1.5, 2.5});
  CHECK(box_of(settling, "smc").values == std::vector<double>{3.0});
  CHECK(box_of(settling, "smc").note == "1 unsettled");
  const Chart& function = settling.distribution;
  CHECK(function.x == std::vector<double>{1.5, 2.5, 3.0});
  REQUIRE(function.series.size() == 2);
  CHECK(function.series[0].values == std::vector<double>{0.5, 1.0, 1.0});
  CHECK(function.series[1].values == std::vector<double>{0.0, 0.0, 0.5});
  // The box drawn, worked out by hand (definition 7 quartiles of {40, 45}: 41.25, 42.5, 43.75;
  // Tukey's fences hold both): its tooltip gives the numbers.
  const std::string svg = distribution_box_plot_svg(peak, column("peak_torque"));
  CHECK_THAT(svg, Catch::Contains("41.25") && Catch::Contains("42.5") && Catch::Contains("43.75"));
}

TEST_CASE("sweep figures: the default panels, and the tuned objective for the sweeps it tuned",
          "[reports][plot]") {
  const std::vector<std::string> defaults =
      column_names(parse_metric_columns(default_metric_list(), "--metrics"));
  Json report = sweep_report();
  CHECK(column_names(sweep_figure_columns(report, "mc")) == defaults);
  // Gains tuned for ITAE on sweeps "train" and "mc" (and another section's for "other"): the
  // runs of "mc" get an ITAE panel after the defaults, and the other section's metric is not
  // drawn.
  report["provenance"]["tuned"] = {
      {"file", "tuned.json"},
      {"sections",
       {{{"id", "a"}, {"sweeps", {"train", "mc"}}, {"objective", {"itae", "peak_torque"}}},
        {{"id", "b"}, {"sweeps", {"other"}}, {"objective", {"iae"}}}}}};
  std::vector<std::string> with_objective = defaults;
  with_objective.push_back("itae");  // peak_torque is a default already: drawn once
  CHECK(column_names(sweep_figure_columns(report, "mc")) == with_objective);
  // A file of one section applies to every run of its controllers, whatever its sweeps.
  report["provenance"]["tuned"]["sections"].erase(0);
  std::vector<std::string> with_iae = defaults;
  with_iae.push_back("iae");
  CHECK(column_names(sweep_figure_columns(report, "mc")) == with_iae);
  // The report's figures: one box-plot sheet and one distribution sheet for the sweep, drawn
  // once though it has two groupings, a panel per metric; --metrics replaces the defaults.
  const ReportFigures figures =
      report_figures(report, ".", parse_metric_columns("ise,peak_torque", "--metrics"));
  std::vector<std::string> names;
  for (const auto& figure : figures.figures) names.push_back(figure.name);
  CHECK(names == std::vector<std::string>{"mc-boxplot", "mc-distribution"});
  const std::string& boxes = figures.figures.front().svg;
  CHECK(std::count(boxes.begin(), boxes.end(), '\n') > 0);
  CHECK_THAT(boxes, Catch::Contains("box plot of ISE") && Catch::Contains("box plot of peak |u|") &&
                        !Catch::Contains("box plot of ITAE"));
}

namespace {

const std::string kKnownOptimum = test::data_path("tuning_known_optimum.json").string();

/// The tuned.json of tests/data/tuning_known_optimum.json (one section, one budget), made once.
const std::filesystem::path& known_optimum_tuning() {
  static const std::filesystem::path file = [] {
    const auto dir = test::scratch_directory("plot-tuning") / "tuning";
    REQUIRE(test::ctrlbench_command({"tune", kKnownOptimum, "--out", dir.string(), "-q"}).code ==
            cli::kSuccess);
    return dir / "tuned.json";
  }();
  return file;
}

}  // namespace

TEST_CASE("plot: a tuning of one budget gives each controller's convergence figure",
          "[reports][plot][tuning][cli]") {
  const auto dir = test::scratch_directory("plot-convergence");
  const auto tuned_file = known_optimum_tuning();
  const Json tuned = Json::parse(test::file_text(tuned_file));
  const auto figures = dir / "figures";
  const auto plotted =
      test::ctrlbench_command({"plot", tuned_file.string(), "--out", figures.string()});
  REQUIRE(plotted.code == cli::kSuccess);
  std::size_t expected_files = 0;
  for (const auto& section : tuned.at("sections")) {
    for (const auto& controller : section.at("controllers")) {
      ++expected_files;
      const std::string name = "convergence-" + section.at("id").get<std::string>() + "-" +
                               controller.at("type").get<std::string>() + ".svg";
      INFO(name);
      CHECK_THAT(plotted.out, Catch::Contains(name));
      const std::string svg = test::file_text(figures / name);
      // The step line has a point per feasible evaluation: a move to the first, then one
      // horizontal and vertical step per later one.
      const Json& convergence = controller.at("convergence");
      const auto feasible = std::count_if(convergence.begin(), convergence.end(),
                                          [](const Json& v) { return v.is_number(); });
      REQUIRE(feasible > 1);
      std::smatch path;
      REQUIRE(std::regex_search(svg, path, std::regex("<path d=\"([^\"]*)\"")));
      const std::string d = path[1];
      CHECK(std::count(d.begin(), d.end(), 'V') == feasible - 1);
    }
  }
  // Each as SVG, PDF and PNG, by default.
  CHECK(std::count(plotted.out.begin(), plotted.out.end(), '\n') ==
        static_cast<long>(3 * expected_files));
  CHECK_THAT(plotted.out, Catch::Contains(".pdf\n") && Catch::Contains(".png\n"));
  // A tuning's figures have no metric to choose.
  const auto with_metrics = test::ctrlbench_command(
      {"plot", tuned_file.string(), "--out", (dir / "refused").string(), "--metrics", "itae"});
  CHECK(with_metrics.code == cli::kInvalidInput);
  CHECK_THAT(with_metrics.err, Catch::Contains("--metrics: a tuning's figures are its "
                                               "convergence and fronts"));
  CHECK_FALSE(std::filesystem::exists(dir / "refused"));
}

TEST_CASE("plot: the box plots of a run with tuned gains show the metric they were tuned for",
          "[reports][plot][tuning][cli]") {
  const auto dir = test::scratch_directory("plot-tuned-run");
  REQUIRE(
      test::ctrlbench_command({"run", kKnownOptimum, "--params", known_optimum_tuning().string(),
                               "--out", (dir / "tuned").string(), "-q"})
          .code == cli::kSuccess);
  REQUIRE(test::ctrlbench_command({"run", kKnownOptimum, "--out", (dir / "default").string(), "-q"})
              .code == cli::kSuccess);
  // The objective is the mean ITAE: its panel (an SVG keeps its text as text) is drawn for the
  // tuned gains' sweeps, not for the default gains'; --metrics chooses the panels.
  const auto boxplot_of = [&](const std::string& run, std::vector<std::string> extra) {
    const auto figures = dir / (run + "-figures");
    std::vector<std::string> args = {"plot", (dir / run / "report.json").string(), "--out",
                                     figures.string()};
    args.insert(args.end(), extra.begin(), extra.end());
    const auto plotted = test::ctrlbench_command(args);
    INFO(plotted.err);
    REQUIRE(plotted.code == cli::kSuccess);
    return test::file_text(figures / "test-boxplot.svg");
  };
  CHECK_THAT(boxplot_of("tuned", {}), Catch::Contains("ITAE") && Catch::Contains("peak |u|"));
  CHECK_THAT(boxplot_of("default", {}), !Catch::Contains("ITAE") && Catch::Contains("peak |u|"));
  const std::string chosen = boxplot_of("default", {"--metrics", "ise,itae"});
  CHECK_THAT(chosen,
             Catch::Contains("ITAE") && Catch::Contains("ISE") && !Catch::Contains("peak |u|"));
  // A metric this ctrlbench does not know is refused before the script runs.
  const auto unknown =
      test::ctrlbench_command({"plot", (dir / "default" / "report.json").string(), "--out",
                               (dir / "refused").string(), "--metrics", "itea"});
  CHECK(unknown.code == cli::kInvalidInput);
  CHECK_THAT(unknown.err, Catch::Contains("--metrics: unknown metric 'itea'"));
  CHECK_FALSE(std::filesystem::exists(dir / "refused"));
}
