#include "core/sim/run_monitor.hpp"

#include <fmt/format.h>

namespace ctrlbench {

RunMonitor::RunMonitor(const SimulationSettings& settings, const ClosedLoopSystem& system,
                       const Integrator& integrator, const std::atomic<bool>* stop_requested,
                       RunWatch* watch, int shared_by)
    : settings_(settings),
      system_(system),
      integrator_(integrator),
      stop_requested_(stop_requested),
      watch_(watch),
      started_(std::chrono::steady_clock::now()),
      wall_time_limit_(settings.wall_time_limit * static_cast<double>(shared_by)) {}

SimulationOutcome RunMonitor::ended(RunStatus status, double t) const {
  SimulationOutcome outcome;
  outcome.status = status;
  outcome.end_time = t;
  outcome.rhs_evaluations = system_.rhs_evaluations();
  outcome.control_updates = control_updates_;
  outcome.integrator_steps = integrator_.steps();
  outcome.controller_allocations = system_.controller_allocations();
  return outcome;
}

SimulationOutcome RunMonitor::stop(RunStatus status, double t, std::string reason) const {
  SimulationOutcome outcome = ended(status, t);
  outcome.reason = std::move(reason);
  outcome.last_finite_state = integrator_.last_finite_state();
  return outcome;
}

SimulationOutcome RunMonitor::stop(IntegrationFailure failure) const {
  return stop(failure.status, failure.time, std::move(failure.reason));
}

std::optional<SimulationOutcome> RunMonitor::at_log_instant(double t,
                                                            const TrajectoryLog& log) const {
  if (stop_requested_ != nullptr && stop_requested_->load(std::memory_order_relaxed)) {
    return ended(RunStatus::kInterrupted, t);
  }
  if (wall_time_limit_ > 0.0 &&
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count() >
          wall_time_limit_) {
    return stop(RunStatus::kTimeout, t,
                fmt::format("wall-clock budget of {:g} s spent at t = {:.6g} s of {:g}",
                            settings_.wall_time_limit, t, settings_.horizon));
  }
  if (watch_ != nullptr) {
    if (auto reason = watch_->check(log)) {
      SimulationOutcome outcome = ended(RunStatus::kStopped, t);
      outcome.reason = std::move(*reason);
      return outcome;
    }
  }
  return std::nullopt;
}

SimulationOutcome RunMonitor::finish(double t) const { return ended(RunStatus::kOk, t); }

}  // namespace ctrlbench
