#include "core/sim/sampled_data_loop.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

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
  if (auto end = begin(initial_state, stop_requested, watch)) return std::move(*end);
  while (true) {
    if (auto failure = integrator_->advance(x_, t_, next_event_time())) {
      return fail(std::move(*failure));
    }
    if (auto end = end_interval()) return std::move(*end);
  }
}

std::optional<SimulationOutcome> SampledDataLoop::begin(const OdeState& initial_state,
                                                        const std::atomic<bool>* stop_requested,
                                                        RunWatch* watch, int shared_by) {
  const SimulationSettings& s = settings_;
  system_.start(SimulationMode::kSampledData);
  x_ = initial_state;
  measured_ = initial_state;
  integrator_.emplace(s, system_, x_);
  monitor_.emplace(s, system_, *integrator_, stop_requested, watch, shared_by);
  log_count_ = std::llround(s.horizon / s.log_period);
  control_count_ = std::llround(s.horizon / s.control_period);
  coincide_ = 1e-9 * std::min(s.log_period, s.control_period);
  next_log_ = 1;
  next_control_ = 1;
  t_ = 0.0;
  if (auto fault = state_fault(x_, s.max_state_norm)) {
    return monitor_->stop(RunStatus::kDiverged, 0.0, "initial " + *fault);
  }
  control_update(0.0);
  monitor_->count_control_update();
  if (!torque_.allFinite()) return monitor_->stop(RunStatus::kDiverged, 0.0, "non-finite torque");
  log_sample(0.0);
  if (next_log_ > log_count_) return monitor_->finish(t_);
  return std::nullopt;
}

SampledDataLoop::EventTimes SampledDataLoop::event_times() const {
  const SimulationSettings& s = settings_;
  return {static_cast<double>(next_log_) * s.log_period,
          next_control_ <= control_count_ ? static_cast<double>(next_control_) * s.control_period
                                          : std::numeric_limits<double>::infinity()};
}

double SampledDataLoop::next_event_time() const {
  const EventTimes next = event_times();
  return std::min(next.log, next.control);
}

std::optional<SimulationOutcome> SampledDataLoop::end_interval() {
  const auto [t_log, t_control] = event_times();
  t_ = std::min(t_log, t_control);
  if (std::abs(t_ - t_control) <= coincide_) {
    advance_controller_state();
    control_update(t_);
    monitor_->count_control_update();
    ++next_control_;
    if (!torque_.allFinite() || !state_derivative_.allFinite()) {
      return monitor_->stop(RunStatus::kDiverged, t_,
                            "non-finite torque or controller state derivative");
    }
  }
  if (std::abs(t_ - t_log) <= coincide_) {
    log_sample(t_);
    ++next_log_;
    if (!torque_.allFinite()) return monitor_->stop(RunStatus::kDiverged, t_, "non-finite torque");
    if (auto end = monitor_->at_log_instant(t_, log_)) return end;
  }
  if (next_log_ > log_count_) return monitor_->finish(t_);
  return std::nullopt;
}

SimulationOutcome SampledDataLoop::fail(IntegrationFailure failure) const {
  return monitor_->stop(std::move(failure));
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
