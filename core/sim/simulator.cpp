#include "core/sim/simulator.hpp"
#include <chrono>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <optional>

#include <fmt/format.h>

#include "core/io/range.hpp"

namespace ctrlbench {
namespace odeint = boost::numeric::odeint;

namespace {

using ConstMap = Eigen::Map<const Vector>;

std::optional<std::string> check_state(const OdeState& x, double bound) {
  double largest = 0.0;
  for (double v : x) {
    if (!std::isfinite(v)) return std::string("non-finite state (NaN or Inf)");
    largest = std::max(largest, std::abs(v));
  }
  if (largest > bound) {
    return fmt::format("state max |x_i| = {:.6g} exceeds max_state_norm = {}", largest,
                       format_number(bound));
  }
  return std::nullopt;
}

bool all_finite(const Vector& v) { return v.allFinite(); }

/// Integrates x from t_begin to t_end, RK4 with fixed steps or Dormand-Prince with error control.
class Integrator {
 public:
  Integrator(const SimulationSettings& s, ClosedLoopSystem& system)
      : settings_(s), system_(system), step_(s.dt) {}

  /// Returns a divergence reason, or nullopt when t_end was reached with a sound state.
  std::optional<std::string> advance(OdeState& x, double t_begin, double t_end,
                                     OdeState& last_finite, double& t_failed, long long& steps) {
    switch (settings_.integrator) {
      case IntegratorType::kRk4:
        return advance_rk4(x, t_begin, t_end, last_finite, t_failed, steps);
      case IntegratorType::kDopri5:
        return advance_dopri5(x, t_begin, t_end, last_finite, t_failed, steps);
      case IntegratorType::kEngine:
        return advance_engine(x, t_begin, t_end, last_finite, t_failed, steps);
    }
    return std::nullopt;
  }

 private:
  /// The physics engine steps itself at its own timestep, which divides every event interval
  /// (the control period is a multiple of it, checked when the suite is read).
  std::optional<std::string> advance_engine(OdeState& x, double t_begin, double t_end,
                                            OdeState& last_finite, double& t_failed,
                                            long long& steps) {
    const double h = system_.engine_timestep();
    const auto count = std::max<long long>(1, std::llround((t_end - t_begin) / h));
    for (long long k = 0; k < count; ++k) {
      const double t = t_begin + static_cast<double>(k) * h;
      last_finite = x;
      system_.engine_step(x, t);
      ++steps;
      if (auto reason = check_state(x, settings_.max_state_norm)) {
        t_failed = t + h;
        return reason;
      }
    }
    return std::nullopt;
  }

  std::optional<std::string> advance_rk4(OdeState& x, double t_begin, double t_end,
                                         OdeState& last_finite, double& t_failed,
                                         long long& steps) {
    // The step divides every event interval (checked when the suite is read), so rounding only
    // removes floating-point noise and each interval ends exactly on its event time.
    const auto count = std::max<long long>(1, std::llround((t_end - t_begin) / settings_.dt));
    const double h = (t_end - t_begin) / static_cast<double>(count);
    for (long long k = 0; k < count; ++k) {
      const double t = t_begin + static_cast<double>(k) * h;
      last_finite = x;
      rk4_.do_step(std::ref(system_), x, t, h);
      ++steps;
      if (auto reason = check_state(x, settings_.max_state_norm)) {
        t_failed = t + h;
        return reason;
      }
    }
    return std::nullopt;
  }

  std::optional<std::string> advance_dopri5(OdeState& x, double t_begin, double t_end,
                                            OdeState& last_finite, double& t_failed,
                                            long long& steps) {
    double t = t_begin;
    const double min_step = minimum_step(t_end);
    while (t < t_end) {
      const bool last = step_ >= t_end - t;
      double h = last ? t_end - t : step_;
      last_finite = x;
      if (static_cast<double>(++tried_steps_) > settings_.max_steps) {
        t_failed = t;
        return fmt::format(
            "step budget exhausted: {} adaptive steps tried before t = {:.6g} s "
            "(limits.max_steps_per_run)",
            tried_steps_ - 1, t);
      }
      const auto result = dopri5_.try_step(std::ref(system_), x, t, h);
      if (result == odeint::success) {
        ++steps;
        if (last) t = t_end;  // land exactly on the event
        if (auto reason = check_state(x, settings_.max_state_norm)) {
          t_failed = t;
          return reason;
        }
        if (!last) step_ = h;  // odeint proposes the next step in h
      } else {
        step_ = h;
      }
      if (step_ < min_step || !std::isfinite(step_)) {
        t_failed = t;
        return fmt::format("step-size collapse: adaptive step {:.3g} s below {:.3g} s", step_,
                           min_step);
      }
    }
    return std::nullopt;
  }

  const SimulationSettings& settings_;
  ClosedLoopSystem& system_;
  double step_;
  long long tried_steps_ = 0;  ///< Dormand-Prince tries, accepted or rejected
  odeint::runge_kutta4<OdeState> rk4_;
  odeint::controlled_runge_kutta<odeint::runge_kutta_dopri5<OdeState>> dopri5_{
      odeint::default_error_checker<double, odeint::range_algebra, odeint::default_operations>(
          settings_.abs_tol, settings_.rel_tol)};
};

}  // namespace

std::size_t Simulator::expected_samples() const {
  return static_cast<std::size_t>(std::llround(settings_.horizon / settings_.log_period)) + 1;
}

SimulationOutcome Simulator::run(ClosedLoopSystem& system, const OdeState& initial_state,
                                 TrajectoryLog& log,
                                 const std::atomic<bool>* stop_requested) const {
  const SimulationSettings& s = settings_;
  const Eigen::Index n = system.dof();
  const Eigen::Index m = system.controller_state_size();
  const bool sampled = s.mode == SimulationMode::kSampledData;

  SimulationOutcome outcome;
  OdeState x = initial_state;
  OdeState last_finite = x;
  Vector torque = Vector::Zero(n);   // commanded by the controller
  Vector applied = Vector::Zero(n);  // delivered by the actuators
  Vector target = Vector::Zero(n);   // sampled-data: the commanded torque within the limit
  Vector state_derivative = Vector::Zero(m);
  Vector signal_values = Vector::Zero(log.signal_count());
  Integrator integrator(s, system);

  // Sampled-data mode: the controller sees `measured` (the sensor model's q~, dq~ and its own
  // state), and the actuators hold `applied`.
  SensorModel sensor(s.sensing, n, s.control_period);
  OdeState measured = x;
  const bool rate_limited = !s.torque_rate_limit.empty();
  const Vector max_step =
      rate_limited
          ? Vector(s.control_period * Eigen::Map<const Vector>(s.torque_rate_limit.data(), n))
          : Vector();
  const auto control_update = [&](double t) {
    Eigen::Map<Vector> q_measured(measured.data(), n), dq_measured(measured.data() + n, n);
    sensor.measure(ConstMap(x.data(), n), ConstMap(x.data() + n, n), q_measured, dq_measured);
    std::copy(x.begin() + 2 * n, x.end(), measured.begin() + 2 * n);
    system.evaluate_controller(t, measured, torque, state_derivative);
    system.apply_actuator_limit(torque, target);
    if (rate_limited) {
      applied += (target - applied).cwiseMax(-max_step).cwiseMin(max_step);
    } else {
      applied = target;
    }
    ++outcome.control_updates;
  };

  const auto log_sample = [&](double t) {
    if (sampled) {
      std::copy(x.begin() + 2 * n, x.end(), measured.begin() + 2 * n);
      system.controller_signals(t, measured, signal_values);
    } else {
      system.evaluate_controller(t, x, torque, state_derivative);
      system.controller_signals(t, x, signal_values);
      system.apply_actuator_limit(torque, applied);
    }
    const ReferenceSample& ref = system.reference_at(t);
    log.append(t, ConstMap(x.data(), n), ConstMap(x.data() + n, n), ref, applied, torque,
               ConstMap(x.data() + 2 * n, m), signal_values);
  };
  const auto stop = [&](double t, std::string reason) {
    outcome.diverged = true;
    outcome.end_time = t;
    outcome.reason = std::move(reason);
    outcome.last_finite_state = last_finite;
    outcome.rhs_evaluations = system.rhs_evaluations();
    return outcome;
  };

  // The wall-clock budget: one clock read per log instant, beside the logging itself.
  const auto started = std::chrono::steady_clock::now();
  const auto over_budget = [&] {
    return s.wall_time_limit > 0.0 &&
           std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count() >
               s.wall_time_limit;
  };

  if (auto reason = check_state(x, s.max_state_norm)) return stop(0.0, "initial " + *reason);
  if (sampled) {
    control_update(0.0);
    system.hold_torque(&applied);
  }
  if (!all_finite(torque)) return stop(0.0, "non-finite torque");
  log_sample(0.0);

  // Events are the log instants k * log_period and, in sampled-data mode, the control instants
  // j * control_period. Times are formed from integer counters, never accumulated.
  const auto log_count = std::llround(s.horizon / s.log_period);
  const auto control_count = sampled ? std::llround(s.horizon / s.control_period) : 0;
  long long next_log = 1;
  long long next_control = 1;
  double t = 0.0;
  const double coincide = 1e-9 * std::min(s.log_period, sampled ? s.control_period : s.log_period);
  while (next_log <= log_count) {
    const double t_log = static_cast<double>(next_log) * s.log_period;
    const double t_control = sampled && next_control <= control_count
                                 ? static_cast<double>(next_control) * s.control_period
                                 : std::numeric_limits<double>::infinity();
    const double t_next = std::min(t_log, t_control);
    double t_failed = t_next;
    if (auto reason =
            integrator.advance(x, t, t_next, last_finite, t_failed, outcome.integrator_steps)) {
      return stop(t_failed, *reason);
    }
    t = t_next;
    if (sampled && std::abs(t - t_control) <= coincide) {
      // Forward-Euler update of the controller state once per period, as a discrete controller
      // on a robot does, then a new torque held until the next instant.
      for (Eigen::Index i = 0; i < m; ++i) {
        x[static_cast<std::size_t>(2 * n + i)] += s.control_period * state_derivative[i];
      }
      control_update(t);
      ++next_control;
      if (!all_finite(torque) || !state_derivative.allFinite()) {
        return stop(t, "non-finite torque or controller state derivative");
      }
    }
    if (std::abs(t - t_log) <= coincide) {
      log_sample(t);
      ++next_log;
      if (!all_finite(torque)) return stop(t, "non-finite torque");
      if (stop_requested != nullptr && stop_requested->load(std::memory_order_relaxed)) {
        // Not a result: the caller drops it, and --resume runs it again from the start.
        system.hold_torque(nullptr);
        outcome.interrupted = true;
        outcome.end_time = t;
        outcome.rhs_evaluations = system.rhs_evaluations();
        return outcome;
      }
      if (over_budget()) {
        outcome = stop(t, fmt::format("wall-clock budget of {:g} s spent at t = {:.6g} s of {:g}",
                                      s.wall_time_limit, t, s.horizon));
        outcome.diverged = false;
        outcome.timed_out = true;
        return outcome;
      }
    }
  }
  system.hold_torque(nullptr);
  outcome.end_time = t;
  outcome.rhs_evaluations = system.rhs_evaluations();
  return outcome;
}

}  // namespace ctrlbench
