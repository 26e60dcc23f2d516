// The falsifier on problems whose answer is known, at its default search settings:
// - computed torque on the exact arm settles from e0 as (1 + omega t) exp(-omega t) |e0|, so
//   over a box of initial errors its worst settling time is at the largest |e0|, a value solved
//   here by bisection: the search must find it to 1e-3 s, and a bound above it is never broken
//   (no false alarm);
// - the planted-violation plugin breaks its declared bound only in a cube of initial errors of
//   known volume fraction p: the search must find it under each of 5 seeds, and the random
//   baseline of N cases finds it about as often as 1 - (1 - p)^N says.
#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>

#include <boost/math/distributions/binomial.hpp>
#include <nlohmann/json.hpp>

#include "falsification/falsification_api.hpp"
#include "support/test_paths.hpp"

using namespace ctrlbench;
using Json = nlohmann::json;

namespace {

/// A suite file of one sweep over `controllers` on a two-link arm resting at its constant
/// reference [0.5, 0.5], with a falsify section `falsify`, written to a scratch folder.
std::string falsify_suite_file(const std::string& label, const Json& controller_grid,
                               const Json& run_extra, const Json& falsify,
                               const Json& plugins = Json::array()) {
  // The exact arm: the true masses are the nominal ones (their defaults differ, as in the paper).
  Json run = {{"plant",
               {{"type", "two-link-arm"},
                {"true", {{"m1", 1.5}, {"m2", 0.5}}},
                {"nominal", {{"m1", 1.5}, {"m2", 0.5}}}}},
              {"reference",
               {{"type", "sinusoid"},
                {"params", {{"offset", {0.5, 0.5}}, {"amplitude", 0.0}, {"frequency", 0.0}}}}},
              {"disturbance", {{"type", "none"}}},
              {"initial_state", {{"q", {0.5, 0.5}}, {"dq", {0.0, 0.0}}}}};
  run.merge_patch(run_extra);
  const Json suite = {{"name", label},
                      {"plugins", plugins},
                      {"sweeps",
                       {{{"id", "cases"},
                         {"run", run},
                         {"grid", {{{"path", "controller"}, {"values", controller_grid}}}}}}},
                      {"falsify", falsify}};
  const auto file = test::scratch_directory(label) / "suite.json";
  std::ofstream(file) << suite.dump(1);
  return file.string();
}

/// The settling time of (1 + w t) exp(-w t) |e0| into band b: where it equals b, by bisection
/// (it decreases for t > 0).
double critically_damped_settling(double omega, double e0, double band) {
  double low = 0.0, high = 100.0 / omega;
  for (int k = 0; k < 200; ++k) {
    const double t = 0.5 * (low + high);
    ((1.0 + omega * t) * std::exp(-omega * t) * e0 > band ? low : high) = t;
  }
  return 0.5 * (low + high);
}

FalsifyPlan plan_of(const std::string& file) {
  SuiteOptions options;
  options.allow_suite_plugins = true;
  return load_falsify_plan(file, options, {});
}

const Json kComputedTorque = {
    {{"type", "computed-torque"}, {"params", {{"kp", 100.0}, {"kd", 20.0}}}}};
const Json kFineSteps = {
    {"horizon", 1.5}, {"log_period", 0.0005}, {"integrator", {{"dt", 0.0005}}}};
const Json kErrorBox = {
    {{"path", "initial_state.q"}, {"low", -1.0}, {"high", 1.0}, {"apply", "add"}}};

}  // namespace

TEST_CASE("falsify: computed torque's worst settling time over a box is found to 1e-3 s",
          "[falsification]") {
  // kp = 100, kd = 20: critically damped at omega = 10 on every joint; the worst case has some
  // |e0_i| = 1, the box's largest.
  const double worst = critically_damped_settling(10.0, 1.0, 0.01);
  REQUIRE(worst == Approx(0.6638).margin(1e-3));
  const Json falsify = {{"sweep", "cases"},
                        {"requirements", {{"metric", "settling_time@0.01"}, {"at_most", 1.0}}},
                        {"axes", kErrorBox},
                        {"early_stopping", false}};
  const FalsifyPlan plan =
      plan_of(falsify_suite_file("falsify-closed-form", kComputedTorque, kFineSteps, falsify));
  REQUIRE(plan.jobs.size() == 1);
  const FalsifyJobResult result = run_falsify_job(plan, 0);
  REQUIRE(result.searches.size() == 1);
  const SearchOutcome& search = result.searches[0];
  // Every run of the default budget, 200 global and 50 local: the local stage starts again from
  // the global stage's next leads each time it converges.
  CHECK(search.cases.size() == 250);
  CHECK(search.local_starts >= 1);
  // No false alarm: the bound of 1 s holds on the whole box.
  CHECK_FALSE(search.violated());
  const RequirementCheck& found = search.worst_check();
  REQUIRE(found.value);
  // The log's resolution is 0.5 ms and the reported time never precedes the crossing.
  CHECK(*found.value == Approx(worst).margin(1e-3));
  CHECK(found.margin == Approx((1.0 - *found.value) / 1.0));
  const std::vector<double>& values = search.cases[*search.worst].values;
  CHECK(std::max(std::abs(values[0]), std::abs(values[1])) == Approx(1.0).margin(2e-3));
  // The random baseline of the same 250 cases does not get closer than the search.
  REQUIRE(result.sampled.size() == 1);
  CHECK(result.sampled[0].worst_check().margin >= found.margin - 1e-9);
}

TEST_CASE("falsify: a bound under the worst case is broken, and the search stops there",
          "[falsification]") {
  const Json falsify = {{"sweep", "cases"},
                        {"requirements", {{"metric", "settling_time@0.01"}, {"at_most", 0.5}}},
                        {"axes", kErrorBox}};
  const FalsifyPlan plan =
      plan_of(falsify_suite_file("falsify-broken", kComputedTorque, kFineSteps, falsify));
  const FalsifyJobResult result = run_falsify_job(plan, 0);
  const SearchOutcome& search = result.searches[0];
  REQUIRE(search.violated());
  CHECK(search.stopped == "violation");
  CHECK(search.cases.size() == static_cast<std::size_t>(*search.first_violation));
  // The run that showed it stopped early; run again to its horizon, it settles after 0.5 s at
  // the time (1 + 10 t) exp(-10 t) |e0| = 0.01 gives for its largest |e0|.
  REQUIRE(search.replayed);
  const RequirementCheck& whole = *search.replayed;
  REQUIRE(whole.value);
  const std::vector<double>& values = search.cases[*search.worst].values;
  const double e0 = std::max(std::abs(values[0]), std::abs(values[1]));
  CHECK(*whole.value == Approx(critically_damped_settling(10.0, e0, 0.01)).margin(1e-3));
  CHECK(whole.margin == Approx((0.5 - *whole.value) / 0.5));
}

namespace {

/// The planted violation: a cube of side 0.14 around e0 = (0.4, -0.3) in the box [-1, 1]^2,
/// on an arm without gravity.
std::string planted_suite(const std::string& label, long long global_evaluations,
                          long long local_evaluations, long long replicates, bool baseline) {
  const Json controller = {
      {{"type", "planted-violation"}, {"params", {{"center", {0.4, -0.3}}, {"radius", 0.07}}}}};
  const Json no_gravity = {{"type", "two-link-arm"},
                           {"true", {{"m1", 1.5}, {"m2", 0.5}, {"gravity", 0.0}}},
                           {"nominal", {{"m1", 1.5}, {"m2", 0.5}, {"gravity", 0.0}}}};
  const Json run = {{"plant", no_gravity},
                    {"horizon", 4.0},
                    {"log_period", 0.002},
                    {"integrator", {{"dt", 0.001}}}};
  const Json falsify = {
      {"sweep", "cases"},
      {"requirements", {{"metric", "settling_time@0.01"}, {"at_most", "declared_bound"}}},
      {"axes", kErrorBox},
      {"search",
       {{"global_evaluations", global_evaluations},
        {"local_evaluations", local_evaluations},
        {"replicates", replicates},
        {"random_baseline", baseline}}}};
  return falsify_suite_file(label, controller, run, falsify,
                            Json::array({CTRLBENCH_PLANTED_PLUGIN}));
}

}  // namespace

TEST_CASE("falsify: the planted violation is found under each of 5 seeds at the default budget",
          "[falsification]") {
  const FalsifyPlan plan = plan_of(planted_suite("falsify-planted", 200, 50, 5, false));
  REQUIRE(plan.jobs.size() == 1);
  const FalsifyJobResult result = run_falsify_job(plan, 0);
  REQUIRE(result.searches.size() == 5);
  for (const SearchOutcome& search : result.searches) {
    INFO("seed " << search.seed << ": " << search.cases.size() << " runs");
    REQUIRE(search.violated());
    // The counterexample lies in the planted cube.
    const std::vector<double>& e0 = search.cases[*search.worst].values;
    CHECK(std::max(std::abs(e0[0] - 0.4), std::abs(e0[1] + 0.3)) < 0.07);
    CHECK(search.worst_check().outcome == "unsettled");
  }
}

// 5,600 runs: [long], so that the sanitized pass skips it (276 s there); the sampling it checks
// runs in the closed-form case's baseline too.
TEST_CASE("falsify: the random baseline finds the planted violation as often as 1 - (1 - p)^N",
          "[falsification][long]") {
  // p = 0.14^2 / 4 = 0.0049; N = 140 cases give P = 1 - (1 - p)^N = 0.497 per seed.
  constexpr double p = 0.14 * 0.14 / 4.0;
  constexpr long long N = 140;
  const double success = 1.0 - std::pow(1.0 - p, static_cast<double>(N));
  constexpr long long seeds = 40;
  const FalsifyPlan plan = plan_of(planted_suite("falsify-baseline", N, 0, seeds, true));
  const FalsifyTarget target = plan.target(plan.jobs[0]);
  long long found = 0;
  for (long long s = 0; s < seeds; ++s) {
    const SearchOutcome sampled =
        sample_counterexample(target, 1 + static_cast<std::uint64_t>(s), N);
    found += sampled.violated() ? 1 : 0;
  }
  // Inside the central 99.8 % of Binomial(40, P).
  const boost::math::binomial_distribution<double> counts(static_cast<double>(seeds), success);
  INFO(found << " of " << seeds << " seeds, expected about " << seeds * success);
  CHECK(static_cast<double>(found) >= boost::math::quantile(counts, 0.001));
  CHECK(static_cast<double>(found) <= boost::math::quantile(counts, 0.999));
}
