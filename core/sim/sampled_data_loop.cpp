#include "core/sim/sampled_data_loop.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/sim/integrator.hpp"
#include "core/sim/run_monitor.hpp"

namespace ctrlbench {
namespace {

using ConstMap = Eigen::Map<const Vector>;

}  // namespace

SampledDataLoop::SampledDataLoop(const SimulationSettings& settings, ClosedLoopSystem& system,
                                 TrajectoryLog& log)
    : settings_(settings),
      system_(system),
      log_(log),
      n_(system.dof()),
      m_(system.controller_state_size()),
      sensor_(settings.sensing, n_, settings.control_period),
      torque_(Vector::Zero(n_)),
      state_derivative_(Vector::Zero(m_)),
      signal_values_(Vector::Zero(log.signal_count())) {}

SimulationOutcome SampledDataLoop::run(const OdeState& initial_state,
                                       const std::atomic<bool>* stop_requested, RunWatch* watch) {
  const SimulationSettings& s = settings_;
  system_.start(SimulationMode::kSampledData);
  x_ = initial_state;
  measured_ = initial_state;
  Integrator integrator(s, system_, x_);
  RunMonitor monitor(s, system_, integrator, stop_requested, watch);
  if (auto fault = state_fault(x_, s.max_state_norm)) {
    return monitor.stop(RunStatus::kDiverged, 0.0, "initial " + *fault);
  }
  control_update(0.0);
  monitor.count_control_update();
  if (!torque_.allFinite()) return monitor.stop(RunStatus::kDiverged, 0.0, "non-finite torque");
  log_sample(0.0);

  // The events: log instants k * log_period and control instants j * control_period, formed
  // from integer counters, never accumulated.
  const auto log_count = std::llround(s.horizon / s.log_period);
  const auto control_count = std::llround(s.horizon / s.control_period);
  const double coincide = 1e-9 * std::min(s.log_period, s.control_period);
  long long next_log = 1;
  long long next_control = 1;
  double t = 0.0;
  while (next_log <= log_count) {
    const double t_log = static_cast<double>(next_log) * s.log_period;
    const double t_control = next_control <= control_count
                                 ? static_cast<double>(next_control) * s.control_period
                                 : std::numeric_limits<double>::infinity();
    const double t_next = std::min(t_log, t_control);
    if (auto failure = integrator.advance(x_, t, t_next)) return monitor.stop(std::move(*failure));
    t = t_next;
    if (std::abs(t - t_control) <= coincide) {
      advance_controller_state();
      control_update(t);
      monitor.count_control_update();
      ++next_control;
      if (!torque_.allFinite() || !state_derivative_.allFinite()) {
        return monitor.stop(RunStatus::kDiverged, t,
                            "non-finite torque or controller state derivative");
      }
    }
    if (std::abs(t - t_log) <= coincide) {
      log_sample(t);
      ++next_log;
      if (!torque_.allFinite()) return monitor.stop(RunStatus::kDiverged, t, "non-finite torque");
      if (auto end = monitor.at_log_instant(t, log_)) return *end;
    }
  }
  return monitor.finish(t);
}

void SampledDataLoop::advance_controller_state() {
  for (Eigen::Index i = 0; i < m_; ++i) {
    x_[static_cast<std::size_t>(2 * n_ + i)] += settings_.control_period * state_derivative_[i];
  }
}

void SampledDataLoop::control_update(double t) {
  Eigen::Map<Vector> q_measured(measured_.data(), n_), dq_measured(measured_.data() + n_, n_);
  sensor_.measure(ConstMap(x_.data(), n_), ConstMap(x_.data() + n_, n_), q_measured, dq_measured);
  std::copy(x_.begin() + 2 * n_, x_.end(), measured_.begin() + 2 * n_);
  system_.evaluate_controller(t, measured_, torque_, state_derivative_);
  system_.actuator().hold(torque_);
}

void SampledDataLoop::log_sample(double t) {
  // The controller's signals from what it sees: its measurement of the last control instant,
  // with its state as it is now.
  std::copy(x_.begin() + 2 * n_, x_.end(), measured_.begin() + 2 * n_);
  system_.controller_signals(t, measured_, signal_values_);
  log_.append(t, ConstMap(x_.data(), n_), ConstMap(x_.data() + n_, n_), system_.reference_at(t),
              system_.actuator().held(), torque_, ConstMap(x_.data() + 2 * n_, m_), signal_values_);
}

}  // namespace ctrlbench
