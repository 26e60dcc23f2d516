#include "core/sim/continuous_loop.hpp"

#include <cmath>

#include "core/sim/integrator.hpp"
#include "core/sim/run_monitor.hpp"

namespace ctrlbench {
namespace {

using ConstMap = Eigen::Map<const Vector>;

}  // namespace

ContinuousLoop::ContinuousLoop(const SimulationSettings& settings, ClosedLoopSystem& system,
                               TrajectoryLog& log)
    : settings_(settings),
      system_(system),
      log_(log),
      n_(system.dof()),
      m_(system.controller_state_size()),
      torque_(Vector::Zero(n_)),
      applied_(Vector::Zero(n_)),
      state_derivative_(Vector::Zero(m_)),
      signal_values_(Vector::Zero(log.signal_count())) {}

SimulationOutcome ContinuousLoop::run(const OdeState& initial_state,
                                      const std::atomic<bool>* stop_requested, RunWatch* watch) {
  system_.start(SimulationMode::kContinuous);
  x_ = initial_state;
  Integrator integrator(settings_, system_, x_);
  const RunMonitor monitor(settings_, system_, integrator, stop_requested, watch);
  if (auto fault = state_fault(x_, settings_.max_state_norm)) {
    return monitor.stop(RunStatus::kDiverged, 0.0, "initial " + *fault);
  }
  log_sample(0.0);

  // The log instants k * log_period, formed from the counter, never accumulated.
  const auto log_count = std::llround(settings_.horizon / settings_.log_period);
  double t = 0.0;
  for (long long k = 1; k <= log_count; ++k) {
    const double t_log = static_cast<double>(k) * settings_.log_period;
    if (auto failure = integrator.advance(x_, t, t_log)) return monitor.stop(std::move(*failure));
    t = t_log;
    log_sample(t);
    if (!torque_.allFinite()) return monitor.stop(RunStatus::kDiverged, t, "non-finite torque");
    if (auto end = monitor.at_log_instant(t, log_)) return *end;
  }
  return monitor.finish(t);
}

void ContinuousLoop::log_sample(double t) {
  system_.evaluate_controller(t, x_, torque_, state_derivative_);
  system_.controller_signals(t, x_, signal_values_);
  system_.actuator().saturate(torque_, applied_);
  log_.append(t, ConstMap(x_.data(), n_), ConstMap(x_.data() + n_, n_), system_.reference_at(t),
              applied_, torque_, ConstMap(x_.data() + 2 * n_, m_), signal_values_);
}

}  // namespace ctrlbench
