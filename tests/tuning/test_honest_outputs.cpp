// What tuned.json, the tables, the page and the printed summary say of a tuning, on tunings
// built to need each statement: gains that end on a bound of their range, gains feasible on the
// training cases that break the budget on test cases, and paired comparisons against gains that
// never met their budget. Built on tests/data/tuning_battery.json, whose closed loop is known:
// computed torque on an exact arm, where the ITAE falls as kp grows.
#include <catch2/catch.hpp>

#include <fstream>
#include <functional>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "app/app.hpp"
#include "support/cli_command.hpp"
#include "support/coreutils_sha256.hpp"
#include "support/test_paths.hpp"

using namespace ctrlbench;

using Json = nlohmann::json;

namespace {

/// The battery suite reduced to its section `id`, edited by `edit`, written to a scratch file.
std::string battery_variant(const std::string& label, const std::string& id,
                            const std::function<void(Json& section)>& edit) {
  Json suite = Json::parse(test::file_text(test::data_path("tuning_battery.json")));
  Json kept = Json::array();
  for (auto& section : suite.at("tuning")) {
    if (section.at("id") == id) kept.push_back(section);
  }
  REQUIRE(kept.size() == 1);
  edit(kept[0]);
  suite["tuning"] = kept;
  const auto file = test::scratch_directory(label) / "suite.json";
  std::ofstream(file) << suite.dump(1);
  return file.string();
}

}  // namespace

TEST_CASE("honest outputs: a gain on a bound of its range is flagged everywhere", "[tuning][cli]") {
  // ITAE alone falls as kp grows: with kp capped at 50, the optimum is kp = 50, on the bound.
  const std::string suite = battery_variant("at-bound", "four-gains", [](Json& section) {
    section["objective"] = {{"metric", "itae"}};
    section["controllers"]["computed-torque"] = {
        {{"name", "kp"}, {"low", 1}, {"high", 50}, {"scale", "log"}},
        {{"name", "kd"}, {"low", 0.5}, {"high", 200}, {"scale", "log"}}};
    section["optimizer"] = {{"global_evaluations", 40}, {"local_evaluations", 40}};
  });
  const auto out = test::scratch_directory("at-bound-out");
  const auto result = test::ctrlbench_command({"tune", suite, "--out", out.string()});
  REQUIRE(result.code == cli::kSuccess);
  const Json tuned = Json::parse(test::file_text(out / "tuned.json"));
  const Json& entry = tuned.at("sections").at(0).at("controllers").at(0);
  CHECK(entry.at("free").at("kp").get<double>() == Approx(50.0).epsilon(1e-3));
  CHECK(entry.at("at_bound") == Json::array({"kp"}));
  CHECK(result.out.find("warning: computed-torque: at bound: kp within 0.1 % of an end of the "
                        "range; widen the range") != std::string::npos);
  CHECK(test::file_text(out / "comparison.md").find("tuned; at bound: kp, widen the range") !=
        std::string::npos);
  CHECK(test::file_text(out / "index.html").find("At bound: kp ended within 0.1 %") !=
        std::string::npos);
  // What a paper cites: the search box, scale and unit of every free parameter, the cases.
  const Json& section = tuned.at("sections").at(0);
  CHECK(section.at("search").at("computed-torque").at(0) ==
        Json({{"name", "kp"}, {"low", 1.0}, {"high", 50.0}, {"scale", "log"}, {"unit", "1/s^2"}}));
  CHECK(section.at("training").at("cases") == 2);
  CHECK(section.at("test").at("cases") == 2);
  CHECK(section.at("test").at("random").at(0).at("path") == "initial_state.q");
  CHECK(entry.at("origin") == Json({{"kind", "built-in"}}));
  const std::string table = test::file_text(out / "comparison.md");
  CHECK(table.find("Search ranges: computed-torque: kp [1, 50] log, kd [0.5, 200] log.") !=
        std::string::npos);
  CHECK(table.find("2 training cases (sweep train); 2 test cases (sweep test, seed 31; "
                   "initial_state.q uniform [0.5, 1.5] scaling)") != std::string::npos);
  CHECK(table.find("train objective: mean itae [rad s^2]") != std::string::npos);
}

TEST_CASE("honest outputs: feasible on the training cases, held on some test cases",
          "[tuning][cli]") {
  // The paper arm's front point at 100 N m binds on the training cases; the test cases start
  // up to 1.5 times farther, so the tuned gains break the bound on some of them.
  const std::string suite = battery_variant("held", "paper-arm", [](Json& section) {
    section["budget"][0]["at_most"] = 100;
    section["test"] = "test-paper-arm";
  });
  const auto out = test::scratch_directory("held-out");
  REQUIRE(test::ctrlbench_command({"tune", suite, "--out", out.string(), "-q"}).code ==
          cli::kSuccess);
  const Json tuned = Json::parse(test::file_text(out / "tuned.json"));
  const Json& entry = tuned.at("sections").at(0).at("controllers").at(0);
  REQUIRE(entry.at("feasible").get<bool>());
  const Json& test_budget = entry.at("test").at("tuned").at("budget").at(0);
  const long long over = test_budget.at("cases_over").get<long long>();
  REQUIRE(over > 0);  // the case this test is about
  const std::string table = test::file_text(out / "comparison.md");
  CHECK(table.find("| feasible on training cases |") != std::string::npos);
  CHECK(table.find("| feasible |") == std::string::npos);
  CHECK(table.find(fmt::format("| {}/2 |", 2 - over)) != std::string::npos);
  CHECK(table.find("peak_torque held on test cases") != std::string::npos);
}

TEST_CASE("honest outputs: a paired comparison warns of infeasible baselines and says which way",
          "[tuning][cli]") {
  // Two sections of PD and computed torque (tests/data/tuning_sections.json), tuned; pd's
  // entries are then marked infeasible in a copy, as a tuning that never met its budget writes.
  const auto out = test::scratch_directory("paired-warning");
  REQUIRE(test::ctrlbench_command({"tune", test::data_path("tuning_sections.json").string(),
                                   "--out", (out / "tuned").string(), "-q"})
              .code == cli::kSuccess);
  Json tuned = Json::parse(test::file_text(out / "tuned" / "tuned.json"));
  for (auto& section : tuned.at("sections")) {
    for (auto& controller : section.at("controllers")) {
      if (controller.at("type") == "pd") controller["feasible"] = false;
    }
  }
  const auto edited = out / "infeasible-pd.json";
  std::ofstream(edited) << tuned.dump(1) << '\n';
  const auto run =
      test::ctrlbench_command({"run", test::data_path("tuning_sections.json").string(), "--params",
                               edited.string(), "--out", (out / "run").string(), "-q"});
  REQUIRE(run.code == cli::kSuccess);
  const Json report = Json::parse(test::file_text(out / "run" / "report.json"));
  // The report names the tuned file it applied, by name and content.
  CHECK(report.at("provenance").at("tuned").at("file") == "infeasible-pd.json");
  CHECK(report.at("provenance").at("tuned").at("sha256") == test::coreutils_sha256(edited));
  const auto compare =
      test::ctrlbench_command({"compare", (out / "run" / "report.json").string(), "--baseline",
                               "pd", "--metric", "itae", "--format", "csv"});
  REQUIRE(compare.code == cli::kSuccess);
  CHECK(compare.out.find("baseline pd: tuned gains infeasible (never met the budget on the "
                         "training cases)") != std::string::npos);
  // The HTML marks a significant row by its direction, not by one colour for both.
  const auto html =
      test::ctrlbench_command({"compare", (out / "run" / "report.json").string(), "--baseline",
                               "pd", "--metric", "itae", "--format", "html"});
  REQUIRE(html.code == cli::kSuccess);
  const bool better = html.out.find("<tr class=\"marked better\"") != std::string::npos;
  const bool worse = html.out.find("<tr class=\"marked worse\"") != std::string::npos;
  CHECK((better || worse));
  CHECK(html.out.find(better ? ">better<" : ">worse<") != std::string::npos);
}
