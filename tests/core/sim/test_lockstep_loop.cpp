// Runs integrated in lockstep (core/sim/lockstep_loop.hpp) against the same runs alone and
// against the Integrator's path through odeint: a run gives the same bytes in any group, and,
// with the portable kernels, the bytes the Simulator gives it.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "core/diagnostics/allocation_counter.hpp"
#include "core/execute/run_executor.hpp"
#include "core/math/math_kernels.hpp"
#include "core/suite/suite.hpp"
#include "support/portable_kernels.hpp"

using namespace ctrlbench;
using Json = nlohmann::json;

namespace {

/// Sampled-data runs of the two-link arm that take lanes: five controllers on arms of different
/// masses from different states, and a pd whose max_state_norm (q2 starts at 2 rad and
/// overshoots it by 2e-6 rad within 10 ms) stops it early.
Json lockstep_suite(double horizon) {
  Json suite = {{"name", "lockstep"},
                {"defaults",
                 {{"plant",
                   {{"type", "two-link-arm"},
                    {"true", {{"m1", 1.5}, {"m2", 0.5}}},
                    {"nominal", {{"m1", 1.5}, {"m2", 0.5}}}}},
                  {"reference", {{"type", "paper"}}},
                  {"disturbance", {{"type", "paper"}}},
                  {"initial_state", {{"q", {0.2, 2.0}}, {"dq", {0, 0}}}},
                  {"horizon", horizon},
                  {"mode", "sampled-data"},
                  {"control_period", 0.001},
                  {"integrator", {{"type", "rk4"}, {"dt", 1e-4}}},
                  {"log_period", 0.001},
                  {"actuator", {{"torque_limit", 50}}}}},
                {"runs", Json::array()}};
  const auto add = [&](const std::string& id, const Json& controller, double m1, double q1) {
    suite["runs"].push_back({{"id", id},
                             {"controller", controller},
                             {"plant", {{"true", {{"m1", m1}}}}},
                             {"initial_state", {{"q", {q1, 2.0}}}}});
  };
  add("aptbc", {{"type", "aptbc"}}, 1.2, 1.0);
  add("pd", {{"type", "pd"}}, 1.8, -0.5);
  add("smc", {{"type", "smc"}}, 1.5, 0.4);
  add("diverging", {{"type", "pd"}}, 1.5, 0.3);
  suite["runs"].back()["divergence"] = {{"max_state_norm", 2.000001}};
  add("fixed-time", {{"type", "fixed-time"}}, 1.1, 0.9);
  add("ntsmc", {{"type", "ntsmc"}}, 1.4, 2.5);
  return suite;
}

Suite parse(const Json& document) { return parse_suite(document, "lockstep.json"); }

std::vector<const RunSpec*> pointers(const Suite& suite) {
  std::vector<const RunSpec*> specs;
  for (const RunSpec& spec : suite.runs) specs.push_back(&spec);
  return specs;
}

/// Whether two results are the same bytes: status, outcome counts and every logged number.
void require_identical(const RunResult& a, const RunResult& b) {
  INFO(a.id << " and " << b.id);
  REQUIRE(a.status == b.status);
  CHECK(a.outcome.end_time == b.outcome.end_time);
  CHECK(a.outcome.reason == b.outcome.reason);
  CHECK(a.outcome.rhs_evaluations == b.outcome.rhs_evaluations);
  CHECK(a.outcome.integrator_steps == b.outcome.integrator_steps);
  CHECK(a.outcome.control_updates == b.outcome.control_updates);
  CHECK(a.outcome.last_finite_state == b.outcome.last_finite_state);
  CHECK(a.metrics.dump() == b.metrics.dump());
  REQUIRE(a.log.has_value() == b.log.has_value());
  if (!a.log) return;
  REQUIRE(a.log->size() == b.log->size());
  CHECK(a.log->time() == b.log->time());
  CHECK((a.log->q().array() == b.log->q().array()).all());
  CHECK((a.log->dq().array() == b.log->dq().array()).all());
  CHECK((a.log->torque().array() == b.log->torque().array()).all());
  CHECK((a.log->controller_state().array() == b.log->controller_state().array()).all());
}

}  // namespace

TEST_CASE("lockstep: a run gives the same bytes in any group as alone", "[lockstep][sim]") {
  const test::KernelsRestored restore;
  const Suite suite = parse(lockstep_suite(1.0));
  const std::vector<const RunSpec*> specs = pointers(suite);
  for (const math_kernels::KernelSet set : math_kernels::available_sets()) {
    REQUIRE(math_kernels::select(set));
    INFO(math_kernels::description());
    std::vector<RunResult> alone;
    for (const RunSpec* spec : specs) alone.push_back(execute_run(*spec));
    // All six in one group, three of them in another, the last two in a third.
    const std::vector<RunResult> grouped = execute_run_group(specs);
    const std::vector<const RunSpec*> middle(specs.begin() + 1, specs.begin() + 4);
    const std::vector<RunResult> three = execute_run_group(middle);
    const std::vector<const RunSpec*> last(specs.begin() + 4, specs.end());
    const std::vector<RunResult> two = execute_run_group(last);
    for (std::size_t k = 0; k < specs.size(); ++k) require_identical(alone[k], grouped[k]);
    for (std::size_t k = 0; k < 3; ++k) require_identical(alone[k + 1], three[k]);
    for (std::size_t k = 0; k < 2; ++k) require_identical(alone[k + 4], two[k]);
    // The diverging run left its group early; the others ran to the horizon.
    CHECK(alone[3].status == RunStatus::kDiverged);
    CHECK(alone[3].outcome.end_time < 1.0);
    CHECK(alone[0].status == RunStatus::kOk);
    CHECK(alone[5].status == RunStatus::kOk);
  }
}

TEST_CASE("lockstep: with the portable kernels, the bytes of the Integrator's odeint path",
          "[lockstep][sim]") {
  // A payload that lands after the horizon leaves the dynamics as they are but keeps the plant
  // out of lanes (Plant::lane_model()): the same runs, through the Simulator and odeint.
  const test::KernelsRestored restore;
  REQUIRE(math_kernels::select(math_kernels::available_sets().size() > 1
                                   ? math_kernels::KernelSet::kPortable
                                   : math_kernels::KernelSet::kScalar));
  Json laned = lockstep_suite(1.0);
  Json classic = laned;
  classic["defaults"]["plant"]["payload"] = {{"mass", 1.0}, {"time", 2.0}};
  const Suite laned_suite = parse(laned), classic_suite = parse(classic);
  const std::vector<RunResult> in_lanes = execute_run_group(pointers(laned_suite));
  for (std::size_t k = 0; k < classic_suite.runs.size(); ++k) {
    require_identical(in_lanes[k], execute_run(classic_suite.runs[k]));
  }
}

TEST_CASE("lockstep: the wide kernels' metrics agree with the portable ones to 1e-9",
          "[lockstep][sim][math]") {
  const test::KernelsRestored restore;
  const auto sets = math_kernels::available_sets();
  if (std::find(sets.begin(), sets.end(), math_kernels::KernelSet::kAvx2) == sets.end()) {
    WARN("this CPU has no AVX2: only the portable kernels to compare");
    return;
  }
  const Suite suite = parse(lockstep_suite(4.0));
  REQUIRE(math_kernels::select(math_kernels::KernelSet::kPortable));
  const std::vector<RunResult> portable = execute_run_group(pointers(suite));
  REQUIRE(math_kernels::select(math_kernels::KernelSet::kAvx2));
  const std::vector<RunResult> wide = execute_run_group(pointers(suite));
  double largest = 0.0;
  for (std::size_t k = 0; k < portable.size(); ++k) {
    INFO(portable[k].id);
    REQUIRE(portable[k].status == wide[k].status);
    if (portable[k].status != RunStatus::kOk) continue;
    for (const auto& [name, value] : portable[k].metrics.items()) {
      if (!value.is_number()) continue;
      const double a = value.get<double>(), b = wide[k].metrics.at(name).get<double>();
      const double relative = a == b ? 0.0 : std::abs(a - b) / std::max(std::abs(a), std::abs(b));
      INFO(name << ": " << a << " against " << b);
      CHECK(relative <= 1e-9);
      largest = std::max(largest, relative);
    }
  }
  // They do differ: the kernels round differently (a few ulp).
  CHECK(largest > 0.0);
}

TEST_CASE("lockstep: the integration allocates nothing per step", "[lockstep][allocation]") {
  // The same group over one and over two seconds: whatever it allocates is set up once, so a
  // longer horizon (10,000 more steps per run) adds nothing.
  const auto allocations = [](double horizon) {
    const Suite suite = parse(lockstep_suite(horizon));
    std::vector<const RunSpec*> specs = pointers(suite);
    specs.erase(specs.begin() + 3);  // the diverging run ends at its own time
    AllocationCounter counter;
    const std::vector<RunResult> results = execute_run_group(specs);
    return counter.count();
  };
  const std::size_t short_run = allocations(1.0), long_run = allocations(2.0);
  INFO("1 s: " << short_run << " allocations, 2 s: " << long_run);
  // The metrics' lists scale with the log, not with the steps: allow what a sample costs them.
  CHECK(long_run <= short_run + 64);
}
