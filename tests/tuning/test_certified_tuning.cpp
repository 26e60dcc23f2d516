// A tuning's certificate and its counterexample-guided ("robust") rounds on a problem whose worst
// case is plain: computed torque on the exact arm from rest, with kd fixed and kp free. Its
// torque at t = 0 is M(q0) (-kp e0) + g(q0), largest at the biggest initial errors, while its
// ITAE falls as kp grows: the tuner drives kp up to where the three training cases' peak
// torque meets the budget, and held-out cases with bigger errors break it.
// - certify must report a worst case at least as bad as the worst held-out case, which this
//   test computes itself by running the test sweep with the tuned gains (`ctrlbench run
//   --params`);
// - robust must end with gains whose certificate finds no violation, and with fewer held-out
//   violations than the plain tuning.
#include <catch2/catch.hpp>

#include <algorithm>
#include <fstream>

#include <nlohmann/json.hpp>

#include "app/app.hpp"
#include "support/cli_command.hpp"
#include "support/test_paths.hpp"

using namespace ctrlbench;
using Json = nlohmann::json;

namespace {

constexpr double kBudget = 60.0;

Json certified_suite(const Json& extra) {
  const Json box = {{{"path", "initial_state.q"},
                     {"distribution", "uniform"},
                     {"low", -1.0},
                     {"high", 1.0},
                     {"apply", "add"}}};
  Json tuning = {
      {"training", "train"},
      {"test", "test"},
      {"controllers",
       {{"computed-torque", {{{"name", "kp"}, {"low", 1}, {"high", 400}, {"scale", "log"}}}}}},
      {"objective", {{"metric", "itae"}, {"aggregate", "mean"}}},
      {"budget", {{{"metric", "peak_torque"}, {"aggregate", "max"}, {"at_most", kBudget}}}},
      {"optimizer", {{"global_evaluations", 24}, {"local_evaluations", 16}, {"seed", 2}}},
      {"certify",
       {{"search", {{"global_evaluations", 60}, {"local_evaluations", 30}, {"seed", 4}}}}}};
  tuning.update(extra);
  return {{"name", "certified-tuning"},
          {"defaults",
           {{"plant",
             {{"type", "two-link-arm"},
              {"true", {{"m1", 1.5}, {"m2", 0.5}}},
              {"nominal", {{"m1", 1.5}, {"m2", 0.5}}}}},
            {"controller", {{"type", "computed-torque"}, {"params", {{"kp", 25}, {"kd", 20}}}}},
            {"reference",
             {{"type", "sinusoid"},
              {"params", {{"offset", {0.5, 0.5}}, {"amplitude", 0.0}, {"frequency", 0.0}}}}},
            {"disturbance", {{"type", "none"}}},
            {"initial_state", {{"q", {0.5, 0.5}}, {"dq", {0, 0}}}},
            {"horizon", 1.5},
            {"mode", "continuous"},
            {"integrator", {{"type", "rk4"}, {"dt", 0.002}}},
            {"log_period", 0.002}}},
          {"sweeps",
           {{{"id", "train"}, {"random", {{"count", 3}, {"seed", 31}, {"axes", box}}}},
            {{"id", "test"}, {"random", {{"count", 40}, {"seed", 32}, {"axes", box}}}}}},
          {"tuning", tuning}};
}

std::filesystem::path write_suite(const std::filesystem::path& dir, const Json& suite) {
  std::filesystem::create_directories(dir);
  const auto file = dir / "suite.json";
  std::ofstream(file) << suite.dump(1);
  return file;
}

Json tune(const std::filesystem::path& suite, const std::filesystem::path& out) {
  const auto tuned =
      test::ctrlbench_command({"tune", suite.string(), "--out", out.string(), "-q", "-j", "2"});
  INFO(tuned.err);
  REQUIRE(tuned.code == cli::kSuccess);
  return Json::parse(test::file_text(out / "tuned.json"));
}

/// The peak torque of every test case with the tuned gains, from `ctrlbench run`'s report.
std::vector<double> held_out_peaks(const std::filesystem::path& suite,
                                   const std::filesystem::path& tuning_dir,
                                   const std::filesystem::path& out) {
  const auto ran =
      test::ctrlbench_command({"run", suite.string(), "--sweep", "test", "--params",
                               (tuning_dir / "tuned.json").string(), "--out", out.string(), "-q"});
  INFO(ran.err);
  REQUIRE(ran.code == cli::kSuccess);
  const Json report = Json::parse(test::file_text(out / "report.json"));
  std::vector<double> peaks;
  for (const auto& run : report.at("runs")) {
    peaks.push_back(run.at("metrics").at("peak_torque").at("max").get<double>());
  }
  return peaks;
}

}  // namespace

TEST_CASE("certify: the worst case found is at least as bad as the worst held-out case",
          "[tuning][falsification][cli]") {
  const auto dir = test::scratch_directory("certified-tuning");
  const auto suite = write_suite(dir, certified_suite(Json::object()));
  const Json tuned = tune(suite, dir / "tuning");
  const Json& entry = tuned.at("sections")[0].at("controllers")[0];
  REQUIRE(entry.at("feasible") == true);
  const std::vector<double> peaks = held_out_peaks(suite, dir / "tuning", dir / "held-out");
  REQUIRE(peaks.size() == 40);
  const double held_out_worst = *std::max_element(peaks.begin(), peaks.end());
  const long long broken =
      std::count_if(peaks.begin(), peaks.end(), [](double p) { return p > kBudget; });
  // The problem is built so that the plain tuning breaks its budget on held-out cases.
  REQUIRE(broken > 0);
  const Json& budget = entry.at("certificate").at("budgets")[0];
  CHECK(budget.at("requirement") == "peak_torque <= 60");
  CHECK(budget.at("violated") == true);
  CHECK(budget.at("worst").at("value").get<double>() >= held_out_worst);
  CHECK(budget.at("held_out").at("violations") == broken);
  CHECK(budget.at("held_out").at("cases") == 40);
  CHECK(budget.at("held_out").at("upper_bound").get<double>() > static_cast<double>(broken) / 40.0);
  // The table says it beside the held-out count.
  const std::string table = test::file_text(dir / "tuning" / "comparison.md");
  CHECK_THAT(table, Catch::Contains("worst found by search"));
}

TEST_CASE("robust: counterexample-guided rounds end unbreakable, with fewer held-out violations",
          "[tuning][falsification][cli]") {
  const auto dir = test::scratch_directory("robust-tuning");
  const Json plain =
      tune(write_suite(dir / "plain", certified_suite(Json::object())), dir / "plain-out");
  const auto suite = write_suite(dir / "robust", certified_suite({{"robust", {{"rounds", 4}}}}));
  const Json tuned = tune(suite, dir / "robust-out");
  const Json& entry = tuned.at("sections")[0].at("controllers")[0];
  const Json& robust = entry.at("robust");
  CHECK(robust.at("ended") == "no violation found");
  const Json& rounds = robust.at("rounds");
  REQUIRE(rounds.size() >= 2);
  CHECK(rounds[0].at("budgets")[0].at("violated") == true);
  CHECK(rounds.back().at("budgets")[0].at("violated") == false);
  CHECK(rounds.back().at("budgets")[0].at("worst_margin").get<double>() >= 0.0);
  for (std::size_t r = 1; r < rounds.size(); ++r) CHECK(rounds[r].at("cases_added").size() == 1);
  CHECK(entry.at("certificate").at("budgets")[0].at("violated") == false);
  // Fewer held-out violations than the plain tuning, counted by running the test cases here.
  const long long plain_broken = plain.at("sections")[0]
                                     .at("controllers")[0]
                                     .at("certificate")
                                     .at("budgets")[0]
                                     .at("held_out")
                                     .at("violations");
  const std::vector<double> peaks = held_out_peaks(suite, dir / "robust-out", dir / "held-out");
  const long long robust_broken =
      std::count_if(peaks.begin(), peaks.end(), [](double p) { return p > kBudget; });
  CHECK(robust_broken < plain_broken);
  CHECK(robust.at("held_out_violations").at("last_round")[0] == robust_broken);
  CHECK(robust.at("held_out_violations").at("first_round")[0] == plain_broken);
}

TEST_CASE("certify: bad sections exit 2 before anything runs", "[tuning][falsification][errors]") {
  const auto dir = test::scratch_directory("certify-bad");
  const auto refused = [&](const Json& suite, const std::string& expected) {
    const auto file = write_suite(dir, suite);
    const auto out = dir / "out";
    const auto result =
        test::ctrlbench_command({"tune", file.string(), "--out", out.string(), "-q"});
    CHECK(result.code == cli::kInvalidInput);
    CHECK_THAT(result.err, Catch::Contains(expected));
    CHECK_FALSE(std::filesystem::exists(out));
  };
  Json no_max = certified_suite(Json::object());
  no_max["tuning"]["budget"][0]["aggregate"] = "mean";
  refused(no_max, "tuning.certify: the section has no budget of aggregate max");
  refused(certified_suite({{"robust", {{"rounds", 0}}}}), "tuning.robust.rounds:");
  refused(certified_suite({{"robust", {{"round", 2}}}}),
          "tuning.robust.round: unknown key 'round' (did you mean 'rounds'?)");
  refused(certified_suite({{"certify", {{"confidence", 1.0}}}}), "tuning.certify.confidence:");
  refused(certified_suite(
              {{"certify", {{"search", {{"global_evaluations", 0}, {"local_evaluations", 0}}}}}}),
          "tuning.certify.search.global_evaluations: the search may make no run");
  Json normal = certified_suite(Json::object());
  normal["sweeps"][1]["random"]["axes"][0] = {{"path", "initial_state.q"},
                                              {"distribution", "normal"},
                                              {"mean", 0.0},
                                              {"std", 0.3},
                                              {"apply", "add"}};
  refused(normal,
          "from a normal distribution, which has no box for the certificate of tuning "
          "section 'tuning' to search");
  // A mass scaled by 0 at the box's low end: every draw of the test sweep passes, the extreme
  // does not, and it is refused before anything runs.
  Json massless = certified_suite(Json::object());
  massless["sweeps"][1]["random"]["axes"].push_back({{"path", "plant.true.m1"},
                                                     {"distribution", "uniform"},
                                                     {"low", 0.0},
                                                     {"high", 1.0},
                                                     {"apply", "scale"}});
  refused(massless, "at plant.true.m1 = 0 (its low), run ");
}
