// The shipped equal-budget comparison (benchmarks/suites/fair-compare.json: sections
// peak-torque, its robust variant peak-torque-robust, actuator-limit and puma560) and its
// committed result (benchmarks/tuned/fair-compare/): the result is of this suite's bytes, `tune`
// makes it again, the tuned gains meet the budget on every training case when run again in full,
// the certificates' worst cases are real and at least the held-out worst, the robust gains that
// the search could not break hold on every held-out case, and no test case shares a seed with a
// training case.
#include <catch2/catch.hpp>

#include <map>
#include <set>

#include <nlohmann/json.hpp>

#include "app/app.hpp"
#include "core/files/file_digest.hpp"
#include "core/run/run_api.hpp"
#include "support/cli_command.hpp"
#include "support/json_near.hpp"
#include "support/portable_kernels.hpp"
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

const std::vector<std::string> kSections = {"peak-torque", "peak-torque-robust", "actuator-limit",
                                            "puma560"};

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

/// The peak torque of the most loaded joint, what a budget of 50 N m on every joint bounds.
double largest_peak(const RunResult& result) {
  double largest = 0.0;
  for (const auto& peak : result.metrics.at("peak_torque").at("per_joint")) {
    largest = std::max(largest, peak.get<double>());
  }
  return largest;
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
      {"peak-torque", {10, 200}},
      {"peak-torque-robust", {10, 200}},
      {"actuator-limit", {10, 200}},
      {"puma560", {8, 50}}};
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

TEST_CASE("fair-compare: each certificate's worst case is real, and no better than held out",
          "[tuning][shipped][falsification]") {
  const nlohmann::json tuned = committed_fair_compare();
  const Suite suite = load_suite(kFairCompareSuite);
  for (const std::string id : {"peak-torque", "peak-torque-robust"}) {
    for (const auto& entry : fair_compare_section(tuned, id).at("controllers")) {
      const std::string type = entry.at("type");
      INFO(id << "/" << type);
      REQUIRE(entry.at("certificate").at("budgets").size() == 1);
      const auto& budget = entry.at("certificate").at("budgets")[0];
      const auto& worst = budget.at("worst");
      // The search covers the test distribution's support, so its worst peak is at least the
      // largest of the 200 held-out draws.
      const auto& test = entry.at("test").at("tuned");
      double held_out_largest = 0.0;
      for (const auto& metric : test.at("metrics")) {
        if (metric.at("metric") == "peak_torque") held_out_largest = metric.at("max");
      }
      CHECK(held_out_largest > 0.0);
      CHECK(worst.at("value").get<double>() >= held_out_largest);
      CHECK(budget.at("held_out").at("violations") == test.at("budget")[0].at("cases_over"));
      // The worst case is a run: the test run of the sweep with the tuned gains, moved to the
      // recorded inputs, gives the recorded peak when run again.
      const RunSpec* nominal = nullptr;
      for (const auto& run : suite.runs) {
        if (run.sweep.at("id") == "test" && run.controller.type == type) nominal = &run;
      }
      REQUIRE(nominal != nullptr);
      nlohmann::json run = nominal->resolved_json();
      run.erase("sweep");
      run["plant"].erase("dof");  // derived from the arm, not an input
      run["id"] = "worst";
      run["controller"]["params"] = entry.at("params");
      const auto& inputs = worst.at("inputs");
      run["initial_state"]["q"] = inputs.at("initial_state.q");
      run["plant"]["true"]["m1"] = inputs.at("plant.true.m1");
      run["plant"]["true"]["m2"] = inputs.at("plant.true.m2");
      const RunSpec spec =
          parse_run(run, suite.file, kFairCompareSuite.parent_path(), suite.limits);
      const std::vector<RunResult> results = execute_runs({&spec}, 1);
      REQUIRE(results.at(0).status == RunStatus::kOk);
      CHECK(largest_peak(results[0]) == Approx(worst.at("value").get<double>()).epsilon(1e-9));
    }
  }
}

TEST_CASE("fair-compare: robust gains the search could not break hold on every held-out case",
          "[tuning][shipped][long]") {
  const nlohmann::json tuned = committed_fair_compare();
  Suite suite = load_suite(kFairCompareSuite);
  TunedChoice choice;
  choice.section = "peak-torque-robust";
  apply_tuned_parameters(suite, read_tuned_parameters(kFairCompareTuned / "tuned.json"), choice);
  std::vector<const RunSpec*> test;
  std::map<std::string, std::uint64_t> recorded;
  for (const auto& run : suite.runs) {
    if (run.sweep.at("id") != "test") continue;
    const auto& entry = fair_compare_entry(tuned, "peak-torque-robust", run.controller.type);
    if (entry.at("robust").at("ended") != "no violation found") continue;
    recorded[run.controller.type] =
        entry.at("robust").at("held_out_violations").at("last_round")[0].get<std::uint64_t>();
    test.push_back(&run);
  }
  // Seven of the ten: all but the APTBC variants, which meet the budget on no training set.
  CHECK(recorded.size() == 7);
  std::map<std::string, std::uint64_t> counted;
  const std::vector<RunResult> results = execute_runs(test, hardware_jobs());
  REQUIRE(results.size() == test.size());
  for (std::size_t k = 0; k < results.size(); ++k) {
    REQUIRE(results[k].status == RunStatus::kOk);
    const bool over = largest_peak(results[k]) > 50.0;
    counted[test[k]->controller.type] += over ? 1 : 0;
  }
  for (const auto& [type, violations] : recorded) {
    INFO(type);
    CHECK(counted[type] == 0);
    CHECK(violations == 0);
  }
}

TEST_CASE("fair-compare: tune makes the committed entry again", "[tuning][shipped][cli][long]") {
  // The cheapest job to tune again; each job is tuned on its own, from its own seed, so its
  // entry does not depend on the others.
  // Made with the portable kernels (docs/reproducibility.md), and made again with them.
  const test::PortableKernels portable;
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
