// The shipped equal-budget comparison (benchmarks/suites/fair-compare.json) and its committed
// result (benchmarks/tuned/fair-compare/): the result is of this suite's bytes, `tune` makes it
// again, the tuned gains meet the budget on every training case when run again in full, and no
// test case shares a seed with a training case.
#include <catch2/catch.hpp>

#include <set>

#include <nlohmann/json.hpp>

#include "app/app.hpp"
#include "core/io/file_digest.hpp"
#include "core/run/run_api.hpp"
#include "support/cli_command.hpp"
#include "support/test_paths.hpp"
#include "tuning/tuning_api.hpp"

using namespace ctrlbench;

namespace {

const std::filesystem::path kFairCompareSuite =
    test::source_path("benchmarks/suites/fair-compare.json");
const std::filesystem::path kFairCompareTuned = test::source_path("benchmarks/tuned/fair-compare");

nlohmann::json committed_fair_compare() {
  return nlohmann::json::parse(test::file_text(kFairCompareTuned / "tuned.json"));
}

/// The committed controller entry of `type`.
const nlohmann::json& fair_compare_entry(const nlohmann::json& tuned, const std::string& type) {
  for (const auto& controller : tuned.at("controllers")) {
    if (controller.at("type") == type) return controller;
  }
  FAIL("no controller " << type << " in the committed tuned.json");
  throw std::logic_error("unreachable");
}

}  // namespace

TEST_CASE("fair-compare: the committed result is of this suite, and every controller is in it",
          "[tuning][shipped]") {
  const nlohmann::json tuned = committed_fair_compare();
  // A suite edited without tuning again is caught here: tune it again (docs/tuning.md).
  CHECK(tuned.at("suite").at("sha256") == sha256_hex(test::file_text(kFairCompareSuite)));
  const Suite suite = load_suite(kFairCompareSuite);
  CHECK(tuned.at("suite").at("run_hash") == suite.run_hash);
  std::set<std::string> types;
  for (const auto& run : suite.runs) types.insert(run.controller.type);
  std::set<std::string> tuned_types;
  for (const auto& controller : tuned.at("controllers")) {
    tuned_types.insert(controller.at("type").get<std::string>());
  }
  CHECK(tuned_types == types);
  // The suite names the committed file: `ctrlbench run` applies it.
  CHECK(std::filesystem::equivalent(suite.tuned_file, kFairCompareTuned / "tuned.json"));
  // The table and the page are those of the committed tuned.json.
  const auto table =
      test::ctrlbench_command({"table", (kFairCompareTuned / "tuned.json").string()});
  REQUIRE(table.code == cli::kSuccess);
  CHECK(table.out == test::file_text(kFairCompareTuned / "comparison.md"));
  // README.md shows that table, as committed.
  CHECK_THAT(test::file_text(test::source_path("README.md")), Catch::Contains(table.out));
}

TEST_CASE("fair-compare: held out means no test case shares a seed with a training case",
          "[tuning][shipped]") {
  const Suite suite = load_suite(kFairCompareSuite);
  std::set<std::uint64_t> training, test;
  for (const auto& run : suite.runs) {
    const std::string sweep = run.sweep.at("id").get<std::string>();
    (sweep == "train" ? training : test).insert(run.sweep.at("seed").get<std::uint64_t>());
  }
  CHECK(training.size() == 16);
  CHECK(test.size() == 200);
  for (const auto seed : test) CHECK(training.count(seed) == 0);
}

TEST_CASE("fair-compare: the tuned gains meet the budget on every training case, run in full",
          "[tuning][shipped][long]") {
  const nlohmann::json tuned = committed_fair_compare();
  Suite suite = load_suite(kFairCompareSuite);
  apply_tuned_parameters(suite, read_tuned_parameters(kFairCompareTuned / "tuned.json"));
  const double at_most = tuned.at("budget").at(0).at("at_most").get<double>();
  std::vector<const RunSpec*> training;
  for (const auto& run : suite.runs) {
    if (run.sweep.at("id") != "train") continue;
    if (!fair_compare_entry(tuned, run.controller.type).at("feasible").get<bool>()) continue;
    training.push_back(&run);
  }
  REQUIRE(!training.empty());
  // Without early stopping: every case to its horizon.
  for (const RunResult& result : execute_runs(training, hardware_jobs())) {
    INFO(result.id);
    REQUIRE(result.status == RunStatus::kOk);
    CHECK(read_metric("peak_torque", result.metrics).number().value() <= at_most);
  }
}

TEST_CASE("fair-compare: tune makes the committed entry again", "[tuning][shipped][cli][long]") {
  // The cheapest controller to tune again; each controller is tuned on its own, from its own
  // seed, so its entry does not depend on the others.
  const std::string type = "aptbc";
  const auto out = test::scratch_directory("fair-compare-retune") / "out";
  const auto result = test::ctrlbench_command(
      {"tune", kFairCompareSuite.string(), "--controllers", type, "--out", out.string(), "-q"});
  REQUIRE(result.code == cli::kSuccess);
  const auto again = nlohmann::json::parse(test::file_text(out / "tuned.json"));
  REQUIRE(again.at("controllers").size() == 1);
  CHECK(again.at("controllers").at(0) == fair_compare_entry(committed_fair_compare(), type));
}
