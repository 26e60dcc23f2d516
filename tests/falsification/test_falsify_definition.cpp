// A falsify section's bad inputs, each refused before anything runs with its file, line, JSON
// path and what is allowed: an axis path a run refuses, low >= high, an unknown metric,
// "declared_bound" for a controller without one or with a horizon shorter than its bound, no axis,
// and the choice of sections and controllers.
#include <catch2/catch.hpp>

#include <fstream>

#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "falsification/falsification_api.hpp"
#include "support/test_paths.hpp"

using namespace ctrlbench;
using Json = nlohmann::json;

namespace {

/// A suite of one sweep "cases" over pd and aptbc (with a random initial state), and `falsify`.
Json section_suite(const Json& falsify, double horizon = 6.0) {
  return {{"name", "falsify-inputs"},
          {"sweeps",
           {{{"id", "cases"},
             {"run", {{"initial_state", {{"q", {1.0, 1.0}}}}, {"horizon", horizon}}},
             {"grid", {{{"path", "controller.type"}, {"values", {"pd", "aptbc"}}}}},
             {"random",
              {{"count", 2},
               {"seed", 1},
               {"axes",
                {{{"path", "initial_state.q[0]"},
                  {"distribution", "uniform"},
                  {"low", -0.5},
                  {"high", 0.5},
                  {"apply", "add"}}}}}}}}},
          {"falsify", falsify}};
}

/// What loading the suite with `falsify` says, or "" when it loads.
std::string refusal(const Json& falsify, const FalsifyChoice& choice = {}, double horizon = 6.0) {
  const auto file = test::scratch_directory("falsify-inputs") / "suite.json";
  std::ofstream(file) << section_suite(falsify, horizon).dump(1);
  try {
    load_falsify_plan(file.string(), {}, choice);
  } catch (const InputError& error) {
    const std::string text = error.what();
    // FILE:LINE: PATH: ...
    CHECK(text.rfind(file.string() + ":", 0) == 0);
    return text.substr(text.find(": ") + 2);
  }
  return "";
}

const Json kPeak = {{"metric", "peak_torque"}, {"at_most", 50}};
const Json kAxis = {{"path", "initial_state.q[1]"}, {"low", -1}, {"high", 1}, {"apply", "add"}};

Json section(Json changes) {
  Json out = {{"sweep", "cases"}, {"requirements", kPeak}, {"axes", {kAxis}}};
  out.merge_patch(changes);
  return out;
}

}  // namespace

TEST_CASE("falsify section: a well-formed section loads, its box by default the sweep's",
          "[falsification]") {
  CHECK(refusal(section(Json::object())).empty());
  Json from_sweep = section(Json::object());
  from_sweep.erase("axes");
  CHECK(refusal(from_sweep).empty());
}

TEST_CASE("falsify section: every bad input is refused with its path and what is allowed",
          "[falsification]") {
  // An axis path a run refuses: found at the box's low end.
  CHECK_THAT(
      refusal(section({{"axes", {{{"path", "initial_state.qq"}, {"low", 0}, {"high", 1}}}}})),
      Catch::StartsWith("falsify.axes[0]: at initial_state.qq = 0 (its low), run "
                        "cases.pd is refused: initial_state.qq:"));
  // low >= high.
  CHECK_THAT(
      refusal(section({{"axes", {{{"path", "initial_state.q[1]"}, {"low", 1}, {"high", 1}}}}})),
      Catch::StartsWith("falsify.axes[0].high:") && Catch::Contains("> 1"));
  // An unbounded distribution has no box.
  CHECK_THAT(
      refusal(section({{"axes",
                        {{{"path", "initial_state.q[1]"},
                          {"distribution", "normal"},
                          {"mean", 0},
                          {"std", 1}}}}})),
      Catch::StartsWith("falsify.axes[0].distribution: axis 'initial_state.q[1]' has no box to "
                        "search: a normal distribution is unbounded; allowed: uniform or "
                        "log-uniform, with low and high"));
  // An unknown metric.
  CHECK_THAT(refusal(section({{"requirements", {{"metric", "itea"}, {"at_most", 1}}}})),
             Catch::StartsWith("falsify.requirements.metric: unknown metric 'itea'"));
  // "declared_bound" on a metric that is not a settling time, and for a controller without one.
  CHECK_THAT(
      refusal(section({{"requirements", {{"metric", "itae"}, {"at_most", "declared_bound"}}}})),
      Catch::StartsWith("falsify.requirements.at_most: \"declared_bound\" is a settling "
                        "bound in seconds, and 'itae' is not a settling time"));
  CHECK_THAT(
      refusal(section(
          {{"requirements", {{"metric", "settling_time@0.01"}, {"at_most", "declared_bound"}}}})),
      Catch::StartsWith("falsify.requirements.at_most: controller 'pd' (run cases.pd) "
                        "declares no settling bound in seconds to check; allowed: a "
                        "number, or a controller that declares one (aptbc)"));
  // aptbc's bound is Ts = 5 s by default: a horizon of 6 s shows it, one of 4 s could not.
  const Json bounded = {
      {"controllers", {"aptbc"}},
      {"requirements", {{"metric", "settling_time@0.01"}, {"at_most", "declared_bound"}}}};
  CHECK(refusal(section(bounded)).empty());
  CHECK_THAT(refusal(section(bounded), {}, 4.0),
             Catch::StartsWith("falsify.requirements.at_most: run cases.aptbc ends at 4 s, not "
                               "after controller 'aptbc''s declared bound 5 s, so no run could "
                               "show a violation; allowed: a horizon longer than the bound"));
  // A search space with no axis.
  CHECK_THAT(refusal(section({{"axes", Json::array()}})),
             Catch::StartsWith("falsify.axes: expected a non-empty array of axes"));
  // Two bounds, or none.
  CHECK_THAT(
      refusal(section({{"requirements", {{"metric", "itae"}, {"at_most", 1}, {"at_least", 0.5}}}})),
      Catch::StartsWith("falsify.requirements.at_least: a requirement gives one bound"));
  // A budget of no run.
  CHECK_THAT(refusal(section({{"search", {{"global_evaluations", 0}, {"local_evaluations", 0}}}})),
             Catch::StartsWith("falsify.search.global_evaluations: the search may make no run"));
  // A controller the sweep does not run, a sweep the suite does not have.
  CHECK_THAT(refusal(section({{"controllers", {"smc"}}})),
             Catch::StartsWith("falsify.controllers[0]: no run of sweep 'cases' has controller "
                               "'smc'; allowed: pd, aptbc"));
  CHECK_THAT(refusal(section({{"sweep", "other"}})),
             Catch::StartsWith("falsify.sweep: no sweep 'other' in the suite; allowed: cases"));
  // Arrays need ids.
  CHECK_THAT(refusal(Json::array({section(Json::object())})),
             Catch::StartsWith("falsify[0]: a section of an array has no \"id\""));
}

TEST_CASE("falsify section: the choice of sections and controllers", "[falsification]") {
  const auto file = test::scratch_directory("falsify-choice") / "suite.json";
  Json named = section(Json::object());
  named["id"] = "peaks";
  std::ofstream(file) << section_suite(Json::array({named})).dump(1);
  FalsifyChoice choice;
  choice.controllers = {"aptbc"};
  const FalsifyPlan plan = load_falsify_plan(file.string(), {}, choice);
  REQUIRE(plan.jobs.size() == 1);
  CHECK(plan.jobs[0].controller == "aptbc");
  CHECK(plan.job_name(plan.jobs[0]) == "peaks/cases.aptbc: peak_torque <= 50");
  CHECK(plan.counterexample_id(plan.jobs[0]) == "peaks.cases.aptbc.r1");
  choice.sections = {"bounds"};
  CHECK_THROWS_WITH(load_falsify_plan(file.string(), {}, choice),
                    Catch::Contains("--sections: no falsify section 'bounds'; allowed: peaks"));
}

TEST_CASE("falsify section: tests/data/falsify_section.json reads as written", "[falsification]") {
  const FalsifyPlan plan =
      load_falsify_plan(test::data_path("falsify_section.json").string(), {}, {});
  REQUIRE(plan.sections.size() == 2);
  const FalsifyDefinition& bounds = plan.sections[0];
  CHECK(bounds.axes_from_sweep);
  CHECK(bounds.axes.size() == 2);
  CHECK(bounds.search.global == FalsifyGlobal::kCrs2);
  CHECK(bounds.search.local == FalsifyLocal::kBobyqa);
  CHECK(bounds.search.global_evaluations == 20);
  CHECK(bounds.early_stopping);
  const FalsifyDefinition& torque = plan.sections[1];
  CHECK(torque.search.global == FalsifyGlobal::kDirect);
  CHECK_FALSE(torque.early_stopping);
  REQUIRE(torque.requirements.size() == 3);
  CHECK(torque.requirements[1].text() == "peak_torque <= [150, 60] per joint");
  CHECK(torque.requirements[2].sense == RequirementSense::kAtLeast);
  // One job per nominal run and requirement: aptbc's bound, then both controllers' three.
  CHECK(plan.jobs.size() == 1 + 2 * 3);
  // The sweep's box: q gets a coordinate per joint, the mass one.
  CHECK(plan.target(plan.jobs[0]).box.dimension() == 3);
}
