// `ctrlbench timing` with tuned gains: it replays the runs with the gains `run` would use (a
// tuned file by --params, or the suite's "tuned"), and adds timings to a report only when the
// report's runs had those gains.
#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include "app/app.hpp"
#include "support/cli_command.hpp"
#include "support/test_paths.hpp"

using namespace ctrlbench;
using Json = nlohmann::json;

TEST_CASE("timing --params: the tuned gains' runs, and a report only of the same gains",
          "[timing][tuning][cli]") {
  const std::string suite = test::data_path("tuning_known_optimum.json").string();
  const auto dir = test::scratch_directory("timing-params");
  const auto tuned = dir / "tuning" / "tuned.json";
  REQUIRE(test::ctrlbench_command({"tune", suite, "--out", (dir / "tuning").string(), "-q"}).code ==
          cli::kSuccess);
  const auto tuned_report = dir / "tuned-run";
  REQUIRE(test::ctrlbench_command(
              {"run", suite, "--params", tuned.string(), "--out", tuned_report.string(), "-q"})
              .code == cli::kSuccess);
  // The report of the tuned gains takes the timings of the tuned gains.
  const auto with_params =
      test::ctrlbench_command({"timing", suite, "--params", tuned.string(), "--passes", "1",
                               "--report", tuned_report.string()});
  INFO(with_params.err);
  CHECK(with_params.code == cli::kSuccess);
  const Json report = Json::parse(test::file_text(tuned_report / "report.json"));
  CHECK(report.at("timing").contains("computed-torque"));
  // The default gains' timings are refused for it, before anything is timed.
  const auto without = test::ctrlbench_command(
      {"timing", suite, "--passes", "1", "--report", tuned_report.string()});
  CHECK(without.code == cli::kInvalidInput);
  CHECK_THAT(without.err,
             Catch::Contains("provenance.tuned: the report's runs ran with the tuned file of "
                             "SHA-256 ") &&
                 Catch::Contains("these timings replay them with the suite's own gains"));
  // Tuned gains belong to a suite's runs: not to --controller's paper scenario.
  const auto controller = test::ctrlbench_command(
      {"timing", "--controller", "pd", "--params", tuned.string(), "--passes", "1"});
  CHECK(controller.code == cli::kInvalidInput);
  CHECK_THAT(controller.err, Catch::Contains("--params: tuned gains belong to a suite's runs"));
  // A choice of section without a tuned file, as for `run`.
  const auto section =
      test::ctrlbench_command({"timing", suite, "--section", "tuning", "--passes", "1"});
  CHECK(section.code == cli::kInvalidInput);
  CHECK_THAT(section.err, Catch::Contains("there is none; allowed: with --params FILE"));
}
