// The tuner against optima computed without it. tests/data/tuning_battery.json holds tuning
// problems of computed torque on exact models of a two-link arm, where the closed loop is the
// linear error equation e'' + kd e' + kp e = 0 on each joint and the torque the arm's inverse
// dynamics along its closed-form solution. tests/tuning/known_optima.py (NumPy, no ctrlbench)
// minimised each over its box by dense and zoomed grids, and along the curve on which a bound
// binds, into tests/data/tuning_battery_optima.json:
// - a front of four peak-torque bounds on two gains, the bound binding at the three tightest
//   and not at the loosest (the objective, ITAE + 0.001 torque energy, has an interior optimum);
// - four gains (kp and kd of each joint of an arm whose joints do not interact), no budget;
// - the paper's arm (gravity, coupled joints): mean ITAE under four binding bounds.
// The tuner runs at its default settings, early stopping on, as a user's section would.
#include <catch2/catch.hpp>

#include <map>

#include <nlohmann/json.hpp>

#include "app/app.hpp"
#include "support/cli_command.hpp"
#include "support/test_paths.hpp"

using namespace ctrlbench;

using Json = nlohmann::json;

namespace {

/// The battery tuned once per process, shared by the test cases.
const std::filesystem::path& battery_folder() {
  static const std::filesystem::path out = [] {
    auto folder = test::scratch_directory("tuning-battery") / "out";
    const auto result = test::ctrlbench_command(
        {"tune", test::data_path("tuning_battery.json").string(), "--out", folder.string(), "-q"});
    REQUIRE(result.code == cli::kSuccess);
    return folder;
  }();
  return out;
}

Json battery_tuned() { return Json::parse(test::file_text(battery_folder() / "tuned.json")); }

/// Each section's known optimum, by the section's id ("front-8", "four-gains").
std::map<std::string, Json> known_optima() {
  const Json optima = Json::parse(test::file_text(test::data_path("tuning_battery_optima.json")));
  std::map<std::string, Json> out;
  for (const auto& problem : optima.at("problems")) {
    for (const auto& point : problem.at("points")) {
      const std::string id = problem.at("id").get<std::string>();
      out[point.contains("at_most") ? id + "-" + point.at("at_most").dump() : id] = point;
    }
  }
  return out;
}

}  // namespace

TEST_CASE("tuning battery: every point within 0.5 % of its known optimum, bounds held",
          "[tuning][battery][cli]") {
  const std::map<std::string, Json> optima = known_optima();
  const Json tuned = battery_tuned();
  REQUIRE(tuned.at("sections").size() == optima.size());
  for (const auto& section : tuned.at("sections")) {
    const std::string id = section.at("id");
    INFO(id);
    const Json& optimum = optima.at(id);
    const Json& entry = section.at("controllers").at(0);
    REQUIRE(entry.at("feasible").get<bool>());
    const double objective = entry.at("training").at("objective").get<double>();
    const double best = optimum.at("objective").get<double>();
    CHECK(objective <= best * 1.005);
    // The reference is the optimum: the tuner never finds better by more than the reference's
    // own resolution (its grids end at cells of 1e-9 of the box).
    CHECK(objective >= best * (1.0 - 1e-5));
    if (optimum.contains("at_most")) {
      const double at_most = optimum.at("at_most").get<double>();
      const double used = entry.at("training").at("budget").at(0).at("value").get<double>();
      CHECK(used <= at_most * (1.0 + 1e-6));
      // Where the bound binds at the optimum, the tuned gains use it; where not, they do not.
      if (optimum.at("binding").get<bool>()) {
        CHECK(used >= at_most * (1.0 - 1e-3));
      } else {
        CHECK(used == Approx(optimum.at("peak_torque").get<double>()).epsilon(1e-3));
      }
    }
    // Why each stage stopped is recorded, and the stages account for every evaluation.
    const Json& stages = entry.at("stages");
    REQUIRE(stages.size() == 2);
    CHECK(stages[0].at("stage") == "global");
    CHECK(stages[1].at("stage") == "local");
    long long counted = 0;
    for (const auto& stage : stages) {
      CHECK_FALSE(stage.at("stopped").get<std::string>().empty());
      counted += stage.at("evaluations").get<long long>();
    }
    CHECK(counted == entry.at("evaluations").get<long long>());
  }
}

TEST_CASE("tuning battery: the local stage sees whole evaluations only", "[tuning][battery][cli]") {
  const std::string history = test::file_text(battery_folder() / "history.jsonl");
  REQUIRE_FALSE(history.empty());
  std::size_t local = 0, stopped_global = 0;
  std::size_t start = history.find('\n') + 1;  // after the header
  while (start < history.size()) {
    const std::size_t end = history.find('\n', start);
    const Json record = Json::parse(history.substr(start, end - start));
    const bool stopped = record.at("stopped_by_budget").get<long long>() > 0 ||
                         record.at("stopped_by_incumbent").get<long long>() > 0;
    if (record.at("stage") == "local") {
      ++local;
      CHECK_FALSE(stopped);
    } else if (stopped) {
      ++stopped_global;
    }
    start = end + 1;
  }
  CHECK(local > 0);
  CHECK(stopped_global > 0);  // early stopping is on, and pays in the global stage
}
