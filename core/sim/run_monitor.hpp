// What the continuous and the sampled-data loops share: how a run ends. It builds the outcome
// (status, time, reason, last sound state, counters) for a stop, and at each log instant checks
// the requests from outside the closed loop: a stop (SIGINT, SIGTERM), the wall-clock budget
// and, when the run is watched (tuning), the watch. One relaxed atomic load and one clock read
// per log instant: real-time safe; a watch is not (core/sim/run_watch.hpp).
#pragma once

#include <atomic>
#include <chrono>
#include <optional>
#include <string>

#include "core/sim/closed_loop_system.hpp"
#include "core/sim/integrator.hpp"
#include "core/sim/run_watch.hpp"
#include "core/sim/simulation_outcome.hpp"
#include "core/sim/simulation_settings.hpp"

namespace ctrlbench {

class RunMonitor {
 public:
  /// \brief The wall-clock budget starts now. A run integrated in a lockstep group of
  /// `shared_by` runs shares the group's time: its budget is that many times its own.
  RunMonitor(const SimulationSettings& settings, const ClosedLoopSystem& system,
             const Integrator& integrator, const std::atomic<bool>* stop_requested,
             RunWatch* watch = nullptr, int shared_by = 1);

  void count_control_update() { ++control_updates_; }

  /// The run stops at t with `status` (diverged, timeout or error) and why.
  SimulationOutcome stop(RunStatus status, double t, std::string reason) const;
  SimulationOutcome stop(IntegrationFailure failure) const;

  /// At a log instant t, once it is in `log`: interrupted, timed out or stopped by the watch,
  /// or nullopt to go on.
  std::optional<SimulationOutcome> at_log_instant(double t, const TrajectoryLog& log) const;

  /// The run reached its horizon at t.
  SimulationOutcome finish(double t) const;

 private:
  SimulationOutcome ended(RunStatus status, double t) const;

  const SimulationSettings& settings_;
  const ClosedLoopSystem& system_;
  const Integrator& integrator_;
  const std::atomic<bool>* stop_requested_;
  RunWatch* watch_;
  std::chrono::steady_clock::time_point started_;
  double wall_time_limit_;  ///< s, 0: none
  long long control_updates_ = 0;
};

}  // namespace ctrlbench
