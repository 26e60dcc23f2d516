// A requirement's margin on runs whose signals are known in closed form (the metrics computed from
// a synthetic one-joint log): a settled and an unsettled settling time against a declared bound,
// a peak at most and at least a bound, a per-joint limit, a failed run; and the watch that ends a
// run once it is broken, at the first check past the crossing.
#include <catch2/catch.hpp>

#include <cmath>

#include "falsification/falsification_api.hpp"

using namespace ctrlbench;

namespace {

constexpr double kStep = 1e-3;
constexpr double kEnd = 10.0;
constexpr std::size_t kSamples = 10001;

/// e(t) = error(t) (qd = 0) and u(t) = torque(t) on one joint, sampled every ms over 10 s.
template <typename E, typename U>
TrajectoryLog margin_log(E error, U torque, std::size_t samples = kSamples) {
  TrajectoryLog log(1, {}, {}, kSamples);
  ReferenceSample ref(1);
  Vector q(1), dq(1), u(1), none(0);
  for (std::size_t k = 0; k < samples; ++k) {
    const double t = static_cast<double>(k) * kStep;
    q[0] = error(t);
    dq[0] = 0.0;
    u[0] = torque(t);
    log.append(t, q, dq, ref, u, u, none, none);
  }
  return log;
}

/// A finished run of that log, its controller declaring a bound of `bound` seconds.
RunResult finished_run(TrajectoryLog log, double bound) {
  RunResult result;
  result.status = RunStatus::kOk;
  MetricSettings settings;
  settings.declared_bound = bound;
  result.metrics = compute_run_metrics(log, settings);
  result.log.emplace(std::move(log));
  result.declared_bound = {{"kind", "predefined"}, {"seconds", bound}};
  return result;
}

Requirement required(const std::string& metric, double bound,
                     RequirementSense sense = RequirementSense::kAtMost) {
  Requirement requirement;
  requirement.column = metric_column(metric, "metric");
  requirement.sense = sense;
  requirement.bound = bound;
  return requirement;
}

Requirement within_declared_bound() {
  Requirement requirement = required("settling_time@0.01", 0.0);
  requirement.declared_bound = true;
  return requirement;
}

RunSpec ten_seconds() {
  RunSpec spec;
  spec.settings.horizon = kEnd;
  return spec;
}

}  // namespace

TEST_CASE("margin: a settling time against the declared bound, settled or not", "[falsification]") {
  // e = 0.8 exp(-t) leaves the band 0.01 for good at t = ln 80 = 4.382 s; the settling time is
  // the next sample's.
  const RunResult settled = finished_run(
      margin_log([](double t) { return 0.8 * std::exp(-t); }, [](double) { return 1.0; }), 5.0);
  const RequirementCheck met = check_requirement(within_declared_bound(), ten_seconds(), settled);
  REQUIRE(met.value);
  CHECK(*met.value == Approx(std::log(80.0)).margin(kStep));
  CHECK(met.margin == Approx((5.0 - *met.value) / 5.0));
  CHECK_FALSE(met.violated);
  CHECK(met.outcome == "met");
  CHECK(met.bound == 5.0);
  // Against a bound of 4 s the same run is a violation by (4 - 4.382) / 4.
  const RequirementCheck late = check_requirement(within_declared_bound(), ten_seconds(),
                                                  finished_run(settled.log.value(), 4.0));
  CHECK(late.violated);
  CHECK(late.margin == Approx((4.0 - std::log(80.0)) / 4.0).margin(kStep / 4.0));
  // e = 0.8 never settles: (T - H) / T - 1 - ln(1 + (0.8 / 0.01 - 1)) = -1 - 1 - ln 80, below
  // every settled run's (T - t_s) / T >= (T - H) / T = -1.
  const RunResult never =
      finished_run(margin_log([](double) { return 0.8; }, [](double) { return 1.0; }), 5.0);
  const RequirementCheck unsettled =
      check_requirement(within_declared_bound(), ten_seconds(), never);
  CHECK(unsettled.violated);
  CHECK(unsettled.outcome == "unsettled");
  CHECK_FALSE(unsettled.value);
  CHECK(unsettled.margin == Approx(-2.0 - std::log(80.0)));
  // An error back inside its band at the last sample settles there, at t = H: a margin of
  // (T - H) / T = -1, above every unsettled run.
  const RunResult back_inside =
      finished_run(margin_log([](double t) { return t < kEnd - 0.0005 ? 0.8 : 0.005; },
                              [](double) { return 1.0; }),
                   5.0);
  const RequirementCheck ends_inside =
      check_requirement(within_declared_bound(), ten_seconds(), back_inside);
  REQUIRE(ends_inside.value);  // it settled at the last sample, t = 10 s
  CHECK(ends_inside.margin == Approx(-1.0));
}

TEST_CASE("margin: a peak at most or at least a bound, per joint, and a failed run",
          "[falsification]") {
  const RunResult run = finished_run(
      margin_log([](double) { return 0.0; }, [](double t) { return 60.0 * std::sin(t); }), 5.0);
  const RequirementCheck over =
      check_requirement(required("peak_torque", 50.0), ten_seconds(), run);
  CHECK(over.value == Approx(60.0).epsilon(1e-6));
  CHECK(over.margin == Approx(-0.2).epsilon(1e-6));
  CHECK(over.violated);
  const RequirementCheck under = check_requirement(
      required("peak_torque", 40.0, RequirementSense::kAtLeast), ten_seconds(), run);
  CHECK(under.margin == Approx(0.5).epsilon(1e-6));
  CHECK_FALSE(under.violated);
  // One joint limited to 40 N m: max_i |u_i| / limit_i = 1.5 against 1.
  Requirement per_joint = required("peak_torque", 1.0);
  per_joint.per_joint = {40.0};
  per_joint.column = per_joint_fraction_column(per_joint.column, per_joint.per_joint);
  CHECK(check_requirement(per_joint, ten_seconds(), run).margin == Approx(-0.5).epsilon(1e-6));
  // A run that diverged is a counterexample by itself, below every finished run.
  RunResult diverged;
  diverged.status = RunStatus::kDiverged;
  const RequirementCheck failed =
      check_requirement(required("peak_torque", 50.0), ten_seconds(), diverged);
  CHECK(failed.violated);
  CHECK(failed.margin == kFailedMargin);
  CHECK(failed.outcome == "failed: diverged");
}

TEST_CASE("margin: the watch ends a run at the first check past the violation", "[falsification]") {
  // u = 10 t passes 50 N m at t = 5 s; the watch checks every 100 samples (a hundredth of the
  // run), so it stops at the 5100th sample, t = 5.099 s, with |u| = 50.99 so far.
  const Requirement peak = required("peak_torque", 50.0);
  RequirementWatch watch(peak, kSamples);
  watch.start(MetricSettings{});
  TrajectoryLog log(1, {}, {}, kSamples);
  ReferenceSample ref(1);
  Vector q = Vector::Zero(1), dq = Vector::Zero(1), u(1), none(0);
  std::optional<std::string> stop;
  std::size_t samples = 0;
  for (std::size_t k = 0; k < kSamples && !stop; ++k) {
    u[0] = 10.0 * static_cast<double>(k) * kStep;
    log.append(static_cast<double>(k) * kStep, q, dq, ref, u, u, none, none);
    stop = watch.check(log);
    samples = log.size();
  }
  REQUIRE(stop);
  CHECK(samples == 5100);
  CHECK(watch.value_at_stop() == Approx(50.99));
  CHECK(watch.margin_at_stop() == Approx((50.0 - 50.99) / 50.0));
  // A settling time <= 2 s: the error still outside its band at the first check after 2 s.
  const Requirement bounded_settling = within_declared_bound();
  RequirementWatch settling(bounded_settling, kSamples);
  MetricSettings bounded;
  bounded.declared_bound = 2.0;
  settling.start(bounded);
  TrajectoryLog slow(1, {}, {}, kSamples);
  stop.reset();
  for (std::size_t k = 0; k < kSamples && !stop; ++k) {
    const double t = static_cast<double>(k) * kStep;
    q[0] = 0.8 * std::exp(-t);  // in the band 0.01 only after 4.382 s
    slow.append(t, q, dq, ref, u, u, none, none);
    stop = settling.check(slow);
    samples = slow.size();
  }
  REQUIRE(stop);
  CHECK(samples == 2100);  // t = 2.099 s
  CHECK(settling.margin_at_stop() == Approx((2.0 - 2.099) / 2.0));
  // A requirement at least a bound is never decided before the horizon.
  CHECK_FALSE(RequirementWatch::can_stop(required("peak_torque", 1.0, RequirementSense::kAtLeast)));
}
