// The shipped equal-budget comparison (benchmarks/suites/fair-compare.json: sections
// peak-torque, actuator-limit and puma560) and its committed result
// (benchmarks/tuned/fair-compare/): the result is of this suite's bytes, `tune` makes it again,
// the tuned gains meet the budget on every training case when run again in full, and no test
// case shares a seed with a training case.
#include <catch2/catch.hpp>

#include <map>
#include <set>

#include <nlohmann/json.hpp>

#include "app/app.hpp"
#include "core/files/file_digest.hpp"
#include "core/run/run_api.hpp"
#include "support/cli_command.hpp"
#include "support/json_near.hpp"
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

const std::vector<std::string> kSections = {"peak-torque", "actuator-limit", "puma560"};

/// The committed section `id`.
const nlohmann::json& fair_compare_section(const nlohmann::json& tuned, const std::string& id) {
  for (const auto& section : tuned.at("sections")) {
    if (section.at("id") == id) return section;
  }
  FAIL("no section " << id << " in the committed tuned.json");
  throw std::logic_error("unreachable");
}

/// The committed entry of controller `type` in section `id`.
const nlohmann::json& fair_compare_entry(const nlohmann::json& tuned, const std::string& id,
                                         const std::string& type) {
  for (const auto& controller : fair_compare_section(tuned, id).at("controllers")) {
    if (controller.at("type") == type) return controller;
  }
  FAIL("no controller " << type << " in section " << id << " of the committed tuned.json");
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
  REQUIRE(tuned.at("sections").size() == kSections.size());
  for (std::size_t s = 0; s < kSections.size(); ++s) {
    const auto& section = tuned.at("sections").at(s);
    CHECK(section.at("id") == kSections[s]);
    std::set<std::string> tuned_types;
    for (const auto& controller : section.at("controllers")) {
      tuned_types.insert(controller.at("type").get<std::string>());
    }
    CHECK(tuned_types == types);
  }
  // The suite names the committed file: `ctrlbench run` applies it.
  CHECK(std::filesystem::equivalent(suite.tuned_file, kFairCompareTuned / "tuned.json"));
  // The table and the page are those of the committed tuned.json.
  const auto table =
      test::ctrlbench_command({"table", (kFairCompareTuned / "tuned.json").string()});
  REQUIRE(table.code == cli::kSuccess);
  CHECK(table.out == test::file_text(kFairCompareTuned / "comparison.md"));
  // README.md shows the paper arm's table under the budget, as committed.
  const auto paper_arm = test::ctrlbench_command(
      {"table", (kFairCompareTuned / "tuned.json").string(), "--section", "peak-torque"});
  REQUIRE(paper_arm.code == cli::kSuccess);
  CHECK_THAT(table.out, Catch::Contains(paper_arm.out));
  CHECK_THAT(test::file_text(test::source_path("README.md")), Catch::Contains(paper_arm.out));
}

TEST_CASE("fair-compare: held out means no test case shares a seed with a training case",
          "[tuning][shipped]") {
  const Suite suite = load_suite(kFairCompareSuite);
  const nlohmann::json tuned = committed_fair_compare();
  const std::map<std::string, std::pair<std::size_t, std::size_t>> cases = {
      {"peak-torque", {10, 200}}, {"actuator-limit", {10, 200}}, {"puma560", {8, 50}}};
  for (const auto& id : kSections) {
    INFO(id);
    const auto& section = fair_compare_section(tuned, id);
    const std::string training_sweep = section.at("training").at("sweep").get<std::string>();
    const std::string test_sweep = section.at("test").at("sweep").get<std::string>();
    std::set<std::uint64_t> training, test;
    for (const auto& run : suite.runs) {
      const std::string sweep = run.sweep.at("id").get<std::string>();
      const auto seed = run.sweep.at("seed").get<std::uint64_t>();
      if (sweep == training_sweep) training.insert(seed);
      if (sweep == test_sweep) test.insert(seed);
    }
    CHECK(training.size() == cases.at(id).first);
    CHECK(test.size() == cases.at(id).second);
    for (const auto seed : test) CHECK(training.count(seed) == 0);
  }
}

TEST_CASE("fair-compare: the tuned gains meet the budget on every training case, run in full",
          "[tuning][shipped][long]") {
  const nlohmann::json tuned = committed_fair_compare();
  Suite suite = load_suite(kFairCompareSuite);
  apply_tuned_parameters(suite, read_tuned_parameters(kFairCompareTuned / "tuned.json"));
  // Per section with a budget: its training sweep and each joint's limit, as the suite declares
  // them (50 N m on the paper's arm; the PUMA 560's datasheet limits).
  const std::map<std::string, std::pair<std::string, std::vector<double>>> budgets = {
      {"peak-torque", {"train", {50.0, 50.0}}},
      {"puma560", {"train-puma", {97.6, 186.4, 89.4, 24.2, 20.1, 21.3}}}};
  for (const auto& [id, budget] : budgets) {
    INFO(id);
    const auto& [sweep, limits] = budget;
    std::vector<const RunSpec*> training;
    for (const auto& run : suite.runs) {
      if (run.sweep.at("id") != sweep) continue;
      if (!fair_compare_entry(tuned, id, run.controller.type).at("feasible").get<bool>()) continue;
      training.push_back(&run);
    }
    REQUIRE(!training.empty());
    // Without early stopping: every case to its horizon.
    for (const RunResult& result : execute_runs(training, hardware_jobs())) {
      INFO(result.id);
      REQUIRE(result.status == RunStatus::kOk);
      const auto& peaks = result.metrics.at("peak_torque").at("per_joint");
      REQUIRE(peaks.size() == limits.size());
      for (std::size_t i = 0; i < limits.size(); ++i) CHECK(peaks[i].get<double>() <= limits[i]);
    }
  }
}

TEST_CASE("fair-compare: tune makes the committed entry again", "[tuning][shipped][cli][long]") {
  // The cheapest job to tune again; each job is tuned on its own, from its own seed, so its
  // entry does not depend on the others.
  const std::string id = "peak-torque", type = "aptbc";
  const auto out = test::scratch_directory("fair-compare-retune") / "out";
  const auto result = test::ctrlbench_command({"tune", kFairCompareSuite.string(), "--sections", id,
                                               "--controllers", type, "--out", out.string(), "-q"});
  REQUIRE(result.code == cli::kSuccess);
  const auto again = nlohmann::json::parse(test::file_text(out / "tuned.json"));
  REQUIRE(again.at("sections").size() == 1);
  REQUIRE(again.at("sections").at(0).at("controllers").size() == 1);
  // Byte for byte on the machine that made it; elsewhere up to the last bits of libm's
  // roundings (support/json_near.hpp), which the optimizer's path then carries along.
  const auto differences =
      test::json_differences(again.at("sections").at(0).at("controllers").at(0),
                             fair_compare_entry(committed_fair_compare(), id, type), 1e-8);
  for (const auto& difference : differences) UNSCOPED_INFO(difference);
  CHECK(differences.empty());
}
