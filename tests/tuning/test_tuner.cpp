// The tuner against a problem whose optimum is known independently: computed torque on the exact
// two-link model makes every joint's error obey e'' + kd e' + kp e = 0, so the ITAE of the free
// response from e(0) = e0, e'(0) = 0 is |e0| f(zeta) with zeta = kd / (2 sqrt(kp)). f is computed
// here from the closed-form response, e(t) / e0 = exp(-zeta w t) (cos(wd t) + zeta / sqrt(1 -
// zeta^2) sin(wd t)), by Simpson's rule, and minimised by golden-section search: no simulation.
#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>

#include <nlohmann/json.hpp>

#include "app/app.hpp"
#include "core/run/run_api.hpp"
#include "support/cli_command.hpp"
#include "support/second_order_response.hpp"
#include "support/test_paths.hpp"
#include "tuning/tuning_api.hpp"
#include "tuning/tuning_history.hpp"

using namespace ctrlbench;

namespace {

struct Loaded {
  Suite suite;
  TuningDefinition definition;
};

Loaded load(const std::filesystem::path& file) {
  Loaded loaded;
  loaded.suite = load_suite(file, {}, [&](const Suite& suite) {
    loaded.definition = read_tuning_definition(suite.tuning, suite);
  });
  return loaded;
}

/// The known-optimum suite with `edit` applied to its JSON, written to a scratch file.
std::filesystem::path edited_suite(const std::string& label,
                                   const std::function<void(nlohmann::json&)>& edit) {
  nlohmann::json suite =
      nlohmann::json::parse(test::file_text(test::data_path("tuning_known_optimum.json")));
  edit(suite);
  const auto file = test::scratch_directory("tuning-" + label) / "suite.json";
  std::ofstream(file) << suite.dump(1);
  return file;
}

}  // namespace

TEST_CASE("tuner: finds the ITAE-optimal damping of computed torque on the exact model",
          "[tuning]") {
  const Loaded loaded = load(test::data_path("tuning_known_optimum.json"));
  REQUIRE(loaded.definition.controllers.size() == 1);
  const auto training =
      runs_per_controller(loaded.definition, loaded.suite, loaded.definition.training_sweep);
  REQUIRE(training[0].size() == 2);
  const TuningOutcome outcome = tune_controller(loaded.definition, 0, training[0], {});
  const double omega = 5.0;  // sqrt(kp), kp = 25 in the suite
  const double expected_kd = 2.0 * test::optimal_damping(omega, 5.0) * omega;
  INFO("independent optimum kd = " << expected_kd);
  CHECK(expected_kd == Approx(7.5245).margin(1e-3));  // zeta = 0.752 for this horizon
  REQUIRE(outcome.best.feasible);
  CHECK(outcome.best.values[0] == Approx(expected_kd).epsilon(0.002));
  // The objective is the mean over the cases of (|e1(0)| + |e2(0)|) f(zeta).
  double mean_error = 0.0;
  for (const RunSpec* run : training[0]) mean_error += run->q0.cwiseAbs().sum() / 2.0;
  CHECK(outcome.best.objective ==
        Approx(mean_error * test::unit_itae(expected_kd / 10.0, omega, 5.0)).epsilon(1e-3));
  CHECK(outcome.evaluations <= loaded.definition.optimizer.global_evaluations +
                                   loaded.definition.optimizer.local_evaluations);
}

TEST_CASE("tuner: the returned gains meet the budget on every training case", "[tuning]") {
  // kp free as well: ITAE falls as kp grows, so the peak-torque budget binds.
  const auto file = edited_suite("budget", [](nlohmann::json& suite) {
    suite["tuning"]["controllers"]["computed-torque"].push_back(
        {{"name", "kp"}, {"low", 1.0}, {"high", 400.0}, {"scale", "log"}});
    suite["tuning"]["budget"][0]["at_most"] = 60.0;
  });
  const Loaded loaded = load(file);
  const auto training =
      runs_per_controller(loaded.definition, loaded.suite, loaded.definition.training_sweep);
  const TuningOutcome outcome = tune_controller(loaded.definition, 0, training[0], {});
  REQUIRE(outcome.best.feasible);
  // Candidates with a large kp break the budget at once: their runs end early.
  CHECK(outcome.stopped_by_budget > 0);
  const auto cases =
      with_free_values(loaded.definition.controllers[0], training[0], outcome.best.values);
  double largest = 0.0;
  for (const auto& run : cases) {
    const RunResult result = execute_run(run);
    REQUIRE(result.status == RunStatus::kOk);
    const double peak = read_metric("peak_torque", result.metrics).number().value();
    CHECK(peak <= 60.0);
    largest = std::max(largest, peak);
  }
  // The constraint is active: the tuner spends the budget it is given.
  CHECK(largest > 0.95 * 60.0);
}

TEST_CASE("tune: the same tuned.json bytes for any --jobs", "[tuning][cli]") {
  const std::string suite = test::data_path("tuning_known_optimum.json").string();
  const auto one = test::scratch_directory("tune-jobs-1") / "out";
  const auto two = test::scratch_directory("tune-jobs-2") / "out";
  REQUIRE(test::ctrlbench_command({"tune", suite, "--out", one.string(), "-q", "-j", "1"}).code ==
          cli::kSuccess);
  REQUIRE(test::ctrlbench_command({"tune", suite, "--out", two.string(), "-q", "-j", "2"}).code ==
          cli::kSuccess);
  const std::string tuned = test::file_text(one / "tuned.json");
  CHECK(tuned == test::file_text(two / "tuned.json"));
  const auto document = nlohmann::json::parse(tuned);
  const auto& controller = document.at("sections").at(0).at("controllers").at(0);
  // The held-out cases: tuned and default gains side by side, over the test sweep's 3 cases.
  CHECK(controller.at("test").at("tuned").at("cases") == 3);
  CHECK(controller.at("test").at("tuned").at("objective").get<double>() <
        controller.at("test").at("untuned").at("objective").get<double>());
  // Every evaluation is in the history, after its header line.
  const std::string history = test::file_text(one / "history.jsonl");
  CHECK(static_cast<long long>(std::count(history.begin(), history.end(), '\n')) ==
        1 + controller.at("evaluations").get<long long>());
  // `run --params` runs the suite with the tuned gains: its test runs give the test objective
  // that tune reported (the mean ITAE over the test sweep).
  const auto rerun = test::scratch_directory("tune-params") / "out";
  REQUIRE(test::ctrlbench_command({"run", suite, "--params", (one / "tuned.json").string(), "--out",
                                   rerun.string(), "-q"})
              .code == cli::kSuccess);
  const auto report = nlohmann::json::parse(test::file_text(rerun / "report.json"));
  double itae_sum = 0.0;
  int test_runs = 0;
  for (const auto& run : report.at("runs")) {
    CHECK(run.at("controller").at("params").at("kd").at(0).get<double>() ==
          controller.at("free").at("kd").get<double>());
    if (run.at("id").get<std::string>().rfind("test.", 0) != 0) continue;
    itae_sum += read_metric("itae", run.at("metrics")).number().value();
    ++test_runs;
  }
  REQUIRE(test_runs == 3);
  CHECK(itae_sum / test_runs ==
        Approx(controller.at("test").at("tuned").at("objective").get<double>()).epsilon(1e-12));
  // The held-out table's metrics are those of the runs: the mean over the test runs of each.
  for (const auto& entry : controller.at("test").at("tuned").at("metrics")) {
    const std::string name = entry.at("metric").get<std::string>();
    std::vector<double> values;
    for (const auto& run : report.at("runs")) {
      if (run.at("id").get<std::string>().rfind("test.", 0) != 0) continue;
      if (const auto v = read_metric(name, run.at("metrics")).number()) values.push_back(*v);
    }
    INFO(name);
    if (entry.contains("settled")) CHECK(entry.at("settled") == values.size());
    REQUIRE(!values.empty());
    double sum = 0.0;
    for (const double v : values) sum += v;
    CHECK(entry.at("mean").get<double>() == Approx(sum / values.size()).epsilon(1e-12));
  }
  // `ctrlbench table` renders the same comparison from tuned.json as tune wrote it.
  const auto table = test::ctrlbench_command({"table", (one / "tuned.json").string()});
  REQUIRE(table.code == cli::kSuccess);
  CHECK(table.out == test::file_text(one / "comparison.md"));
  CHECK_THAT(table.out, Catch::Contains("| computed-torque | tuned | yes |"));
  CHECK_THAT(table.out, Catch::Contains("| computed-torque | default |"));
  // A suite naming the tuned file runs with its gains, unless --default-gains.
  const auto named = edited_suite("named-tuned", [&](nlohmann::json& edited) {
    edited["tuned"] = std::filesystem::absolute(one / "tuned.json").string();
  });
  for (const bool defaults : {false, true}) {
    const auto out_dir = test::scratch_directory(defaults ? "tuned-key-off" : "tuned-key") / "o";
    std::vector<std::string> args{"run", named.string(), "--out", out_dir.string(), "-q"};
    if (defaults) args.emplace_back("--default-gains");
    REQUIRE(test::ctrlbench_command(args).code == cli::kSuccess);
    const auto runs = nlohmann::json::parse(test::file_text(out_dir / "report.json")).at("runs");
    CHECK(runs.at(0).at("controller").at("params").at("kd").at(0).get<double>() ==
          (defaults ? 2.0 : controller.at("free").at("kd").get<double>()));
  }
  // A second tuning into the same folder is refused without --force.
  const auto again = test::ctrlbench_command({"tune", suite, "--out", one.string(), "-q"});
  CHECK(again.code == cli::kInvalidInput);
  CHECK_THAT(again.err, Catch::Contains("--force"));
}

TEST_CASE("tune: bad tuning sections are refused before anything runs", "[tuning][cli]") {
  struct Case {
    const char* label;
    std::function<void(nlohmann::json&)> edit;
    const char* message;
  };
  const std::vector<Case> cases = {
      {"unknown-controller",
       [](nlohmann::json& s) {
         s["tuning"]["controllers"]["nope"] = s["tuning"]["controllers"]["computed-torque"];
       },
       "tuning.controllers.nope: unknown controller 'nope'; allowed:"},
      {"unknown-parameter",
       [](nlohmann::json& s) { s["tuning"]["controllers"]["computed-torque"][0]["name"] = "kq"; },
       "'kq' is not a number parameter of the controller; allowed: kp, kd, ki"},
      {"outside-range",
       [](nlohmann::json& s) { s["tuning"]["controllers"]["computed-torque"][0]["low"] = -1; },
       "controllers.computed-torque[0].low: -1 is outside the range of 'kd'; allowed: kd > 0"},
      {"log-ratio-overflow",
       [](nlohmann::json& s) {
         auto& kd = s["tuning"]["controllers"]["computed-torque"][0];
         kd["low"] = 1e-200;
         kd["high"] = 1e200;
       },
       "controllers.computed-torque[0].high: the bounds low = 1e-200, high = 1e+200 make "
       "candidates that are not finite (high / low overflows)"},
      {"empty-bounds",
       [](nlohmann::json& s) { s["tuning"]["controllers"]["computed-torque"][0]["high"] = 1; },
       "the bounds are empty: low = 1, high = 1; allowed: high > low"},
      {"unknown-metric", [](nlohmann::json& s) { s["tuning"]["objective"]["metric"] = "itea"; },
       "tuning.objective.metric"},
      {"zero-budget", [](nlohmann::json& s) { s["tuning"]["budget"][0]["at_most"] = 0; },
       "tuning.budget[0].at_most"},
      {"shared-seeds", [](nlohmann::json& s) { s["sweeps"][1]["random"]["seed"] = 11; },
       "shares sample seed"},
  };
  for (const auto& c : cases) {
    INFO(c.label);
    const auto file = edited_suite(c.label, c.edit);
    const auto out = file.parent_path() / "out";
    const auto result = test::ctrlbench_command({"tune", file.string(), "--out", out.string()});
    CHECK(result.code == cli::kInvalidInput);
    CHECK_THAT(result.err, Catch::Contains(c.message) && Catch::Contains("suite.json:"));
    CHECK_FALSE(std::filesystem::exists(out));
  }
  // A controller the section does not tune.
  const auto out = test::scratch_directory("tune-unknown-controller") / "out";
  const auto unknown =
      test::ctrlbench_command({"tune", test::data_path("tuning_known_optimum.json").string(),
                               "--controllers", "pd", "--out", out.string()});
  CHECK(unknown.code == cli::kInvalidInput);
  CHECK_THAT(unknown.err, Catch::Contains("'pd' is not tuned by this suite; allowed: "
                                          "computed-torque"));
  CHECK_FALSE(std::filesystem::exists(out));
}

TEST_CASE("tune --resume: an interrupted history gives the uninterrupted tuned.json",
          "[tuning][cli]") {
  const std::string suite = test::data_path("tuning_known_optimum.json").string();
  const auto whole = test::scratch_directory("tune-resume-whole") / "out";
  REQUIRE(test::ctrlbench_command({"tune", suite, "--out", whole.string(), "-q"}).code ==
          cli::kSuccess);
  const std::string history = test::file_text(whole / "history.jsonl");
  // A kill after 20 evaluations, in the middle of writing the 21st line.
  std::size_t cut = 0;
  for (int line = 0; line < 21; ++line) cut = history.find('\n', cut) + 1;
  const auto resumed = test::scratch_directory("tune-resume-cut") / "out";
  std::filesystem::create_directories(resumed);
  std::ofstream(resumed / "history.jsonl") << history.substr(0, cut) << "{\"index\": 20, \"sta";
  const auto result =
      test::ctrlbench_command({"tune", suite, "--out", resumed.string(), "-q", "--resume"});
  REQUIRE(result.code == cli::kSuccess);
  CHECK(test::file_text(resumed / "tuned.json") == test::file_text(whole / "tuned.json"));
  CHECK(test::file_text(resumed / "history.jsonl") == history);
  // A history of another tuning is refused.
  const auto other = test::scratch_directory("tune-resume-other") / "out";
  std::filesystem::create_directories(other);
  std::ofstream(other / "history.jsonl") << "{\"suite\": \"another\"}\n";
  const auto refused =
      test::ctrlbench_command({"tune", suite, "--out", other.string(), "-q", "--resume"});
  CHECK(refused.code == cli::kInvalidInput);
  CHECK_THAT(refused.err, Catch::Contains("not the history of this tuning"));
}

namespace {

/// `text` with the first occurrence of `from` after byte `start` replaced by `to`.
std::string edited(std::string text, std::size_t start, const std::string& from,
                   const std::string& to) {
  const auto at = text.find(from, start);
  REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}

/// The byte where line `line` (from 1) of `text` starts.
std::size_t line_start(const std::string& text, int line) {
  std::size_t at = 0;
  for (int k = 1; k < line; ++k) at = text.find('\n', at) + 1;
  return at;
}

}  // namespace

TEST_CASE("tune --resume and --merge: an edited record or shard is refused with its line",
          "[tuning][cli][errors]") {
  const std::string suite = test::data_path("tuning_known_optimum.json").string();
  const auto whole = test::scratch_directory("tune-forged-whole") / "out";
  REQUIRE(test::ctrlbench_command({"tune", suite, "--out", whole.string(), "-q"}).code ==
          cli::kSuccess);
  const std::string history = test::file_text(whole / "history.jsonl");
  // Every record carries the checksum of its header and content.
  const auto header = nlohmann::json::parse(history.substr(0, history.find('\n')));
  CHECK(header.at("schema_version") == kHistorySchemaVersion);
  const auto fifth = nlohmann::json::parse(
      history.substr(line_start(history, 5), line_start(history, 6) - line_start(history, 5) - 1));
  CHECK(fifth.at("sha256") == history_record_checksum(header, fifth));

  // Line 5 says feasible = false where the tuning found otherwise, or the other way: forged.
  const std::string feasible =
      fifth.at("feasible").get<bool>() ? "\"feasible\":true" : "\"feasible\":false";
  const std::string forged_value =
      fifth.at("feasible").get<bool>() ? "\"feasible\":false" : "\"feasible\":true";
  std::string forged = edited(history, line_start(history, 5), feasible, forged_value);
  forged = forged.substr(0, line_start(forged, 10));  // interrupted after nine lines
  const auto resumed = test::scratch_directory("tune-forged-resume") / "out";
  std::filesystem::create_directories(resumed);
  std::ofstream(resumed / "history.jsonl") << forged;
  const auto refused =
      test::ctrlbench_command({"tune", suite, "--out", resumed.string(), "-q", "--resume"});
  CHECK(refused.code == cli::kInvalidInput);
  CHECK_THAT(refused.err, Catch::Contains("history.jsonl:5: sha256: the record does not match its "
                                          "checksum"));
  CHECK_FALSE(std::filesystem::exists(resumed / "tuned.json"));
  CHECK(test::file_text(resumed / "history.jsonl") == forged);

  // A record of another tuning's history does not match this header either.
  std::string moved = history.substr(0, line_start(history, 3));
  moved = edited(moved, 0, "\"suite_sha256\":\"", "\"suite_sha256\":\"0");
  // (the header now names another suite's bytes: the whole file is another tuning's)
  const auto other = test::scratch_directory("tune-forged-other") / "out";
  std::filesystem::create_directories(other);
  std::ofstream(other / "history.jsonl") << moved;
  CHECK_THAT(
      test::ctrlbench_command({"tune", suite, "--out", other.string(), "-q", "--resume"}).err,
      Catch::Contains("not the history of this tuning"));

  // A history of version 1 (records without checksums) is named as such.
  const auto old = test::scratch_directory("tune-forged-old") / "out";
  std::filesystem::create_directories(old);
  auto old_header = header;
  old_header.erase("schema_version");
  std::ofstream(old / "history.jsonl") << old_header.dump() << '\n';
  CHECK_THAT(test::ctrlbench_command({"tune", suite, "--out", old.string(), "-q", "--resume"}).err,
             Catch::Contains("history.jsonl:1: schema_version: a history of version 1, whose "
                             "records carry no checksum; allowed: version 2"));

  // A fresh tune into the folder of an interrupted one keeps its history.
  const auto interrupted = test::scratch_directory("tune-interrupted") / "out";
  std::filesystem::create_directories(interrupted);
  const std::string partial = history.substr(0, line_start(history, 10));
  std::ofstream(interrupted / "history.jsonl") << partial;
  const auto fresh = test::ctrlbench_command({"tune", suite, "--out", interrupted.string(), "-q"});
  CHECK(fresh.code == cli::kInvalidInput);
  CHECK_THAT(fresh.err, Catch::Contains("holds the history of an interrupted tuning; allowed: "
                                        "--resume to continue it, --force to start again"));
  CHECK(test::file_text(interrupted / "history.jsonl") == partial);

  // A shard's history edited before the merge.
  const auto sharded = test::scratch_directory("tune-forged-shards");
  for (const char* shard : {"1/2", "2/2"}) {
    REQUIRE(
        test::ctrlbench_command({"tune", suite, "--shard", shard, "--out", sharded.string(), "-q"})
            .code == cli::kSuccess);
  }
  const auto shard_history = sharded / "history-1-of-2.jsonl";
  REQUIRE(std::filesystem::exists(shard_history));
  const std::string shard_text = test::file_text(shard_history);
  const auto third = nlohmann::json::parse(shard_text.substr(
      line_start(shard_text, 3), line_start(shard_text, 4) - line_start(shard_text, 3) - 1));
  const std::string objective = third.at("objective").dump();
  std::ofstream(shard_history) << edited(shard_text, line_start(shard_text, 3),
                                         "\"objective\":" + objective, "\"objective\":0.001");
  const auto merge =
      test::ctrlbench_command({"tune", suite, "--merge", "--out", sharded.string(), "-q"});
  CHECK(merge.code == cli::kInvalidInput);
  CHECK_THAT(merge.err,
             Catch::Contains("history-1-of-2.jsonl:3: sha256: the record does not match"));
  CHECK_FALSE(std::filesystem::exists(sharded / "tuned.json"));
}

TEST_CASE("tune: an objective that overflows is a failed candidate, and its history resumes",
          "[tuning][cli]") {
  // Peak torques of tens of N m times 1e308: every candidate's objective is infinite.
  const auto suite = edited_suite("overflowing-objective", [](nlohmann::json& s) {
    s["tuning"]["objective"] = {{"metric", "peak_torque"}, {"aggregate", "max"}, {"weight", 1e308}};
  });
  const auto whole = suite.parent_path() / "whole";
  const auto tuned =
      test::ctrlbench_command({"tune", suite.string(), "--out", whole.string(), "-q"});
  REQUIRE(tuned.code == cli::kSuccess);
  const std::string history = test::file_text(whole / "history.jsonl");
  std::size_t records = 0;
  for (std::size_t at = history.find('\n') + 1; at < history.size();
       at = history.find('\n', at) + 1) {
    const auto record = nlohmann::json::parse(history.substr(at, history.find('\n', at) - at));
    CHECK(record.at("objective") == kFailedCandidateObjective);
    CHECK(record.at("feasible") == false);
    ++records;
  }
  CHECK(records > 30);  // the 30 of the global stage, and the local stage's
  const auto entry = nlohmann::json::parse(test::file_text(whole / "tuned.json"))
                         .at("sections")[0]
                         .at("controllers")[0];
  CHECK(entry.at("feasible") == false);
  // Cut after 20 evaluations: --resume reads every recorded objective back.
  const auto resumed = suite.parent_path() / "resumed";
  std::filesystem::create_directories(resumed);
  std::ofstream(resumed / "history.jsonl") << history.substr(0, line_start(history, 22));
  REQUIRE(
      test::ctrlbench_command({"tune", suite.string(), "--out", resumed.string(), "-q", "--resume"})
          .code == cli::kSuccess);
  CHECK(test::file_text(resumed / "tuned.json") == test::file_text(whole / "tuned.json"));
}

TEST_CASE("early stop: a run ends at the first check where its ITAE or peak so far decides",
          "[tuning]") {
  Loaded loaded = load(test::data_path("tuning_known_optimum.json"));
  const auto training =
      runs_per_controller(loaded.definition, loaded.suite, loaded.definition.training_sweep);
  const RunSpec& run = *training[0][0];
  const std::size_t cases = training[0].size();
  const RunResult full = execute_run(run);
  REQUIRE(full.status == RunStatus::kOk);
  const TrajectoryLog& log = *full.log;
  const std::size_t n = log.size();
  // The ITAE so far by the trapezoid rule, and the peak |u| so far, from the logged signals.
  std::vector<double> itae(n, 0.0), peak(n, 0.0);
  const auto t = log.time();
  const auto weighted_error = [&](std::size_t k) {
    const auto row = static_cast<Eigen::Index>(k);
    return t[k] * (log.q().row(row) - log.qd().row(row)).cwiseAbs().sum();
  };
  for (std::size_t k = 0; k < n; ++k) {
    const double u = log.torque().row(static_cast<Eigen::Index>(k)).cwiseAbs().maxCoeff();
    peak[k] = k == 0 ? u : std::max(peak[k - 1], u);
    if (k > 0) {
      itae[k] = itae[k - 1] + 0.5 * (t[k] - t[k - 1]) * (weighted_error(k) + weighted_error(k - 1));
    }
  }
  const std::size_t every = n / kEarlyStopChecksPerRun;
  const auto first_check_where = [&](const std::function<bool(std::size_t)>& decides) {
    for (std::size_t k = every; k < n; k += every) {
      if (decides(k)) return k;
    }
    return n;
  };

  SECTION("unable to beat the incumbent: the ITAE so far over N exceeds it") {
    const double incumbent = itae[n - 1] / static_cast<double>(cases) / 2.0;
    const std::size_t first = first_check_where(
        [&](std::size_t k) { return itae[k] / static_cast<double>(cases) > incumbent; });
    REQUIRE(first < n - 1);
    CaseWatch watch(loaded.definition, cases, incumbent, n);
    const RunResult stopped = execute_run(run, nullptr, &watch);
    REQUIRE(stopped.status == RunStatus::kStopped);
    CHECK(watch.cause() == EarlyStopCause::kIncumbent);
    CHECK(stopped.log->size() == first + 1);
    CHECK(stopped.outcome.end_time == Approx(t[first]).margin(1e-12));
    CHECK(watch.objective_values().at(0) == Approx(itae[first]).epsilon(1e-9));
    CHECK(stopped.metrics.is_null());
  }
  SECTION("over the budget: the peak so far exceeds what one case may reach") {
    loaded.definition.budget.at(0).at_most = 0.5 * peak[n - 1];
    const std::size_t first = first_check_where([&](std::size_t k) {
      return peak[k] > loaded.definition.budget[0].at_most;  // a max over the cases
    });
    CaseWatch watch(loaded.definition, cases, std::nullopt, n);
    const RunResult stopped = execute_run(run, nullptr, &watch);
    REQUIRE(stopped.status == RunStatus::kStopped);
    CHECK(watch.cause() == EarlyStopCause::kBudget);
    CHECK(stopped.log->size() == first + 1);
    CHECK(watch.budget_values().at(0) == Approx(peak[first]).epsilon(1e-12));
  }
  SECTION("a watch that never decides leaves the run as it was") {
    CaseWatch watch(loaded.definition, cases, std::nullopt, n);
    const RunResult watched = execute_run(run, nullptr, &watch);
    REQUIRE(watched.status == RunStatus::kOk);
    CHECK(watch.cause() == EarlyStopCause::kNone);
    CHECK(watched.metrics == full.metrics);
  }
}

TEST_CASE("tuner: early stopping counts its runs and leaves the optimum where it was", "[tuning]") {
  const Loaded loaded = load(test::data_path("tuning_known_optimum.json"));
  const auto training =
      runs_per_controller(loaded.definition, loaded.suite, loaded.definition.training_sweep);
  const TuningOutcome stopping = tune_controller(loaded.definition, 0, training[0], {});
  TuningDefinition full_runs = loaded.definition;
  full_runs.early_stopping = false;
  const TuningOutcome complete = tune_controller(full_runs, 0, training[0], {});
  CHECK(stopping.stopped_by_incumbent > 0);
  CHECK(stopping.training_runs == stopping.evaluations * 2);
  CHECK(complete.stopped_by_incumbent + complete.stopped_by_budget == 0);
  REQUIRE(stopping.best.feasible);
  REQUIRE(complete.best.feasible);
  // Both find the optimum of the first test (kd = 7.5245) to the same tolerance.
  CHECK(stopping.best.values[0] == Approx(7.5245).epsilon(0.002));
  CHECK(complete.best.values[0] == Approx(7.5245).epsilon(0.002));
  // The best candidate ran every case to its horizon.
  CHECK(stopping.best.complete());
}
