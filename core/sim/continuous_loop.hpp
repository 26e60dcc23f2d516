// Continuous mode: the controller is inside the ODE right-hand side, and its state is integrated
// with the plant's. The loop integrates from one log instant to the next and logs each one.
#pragma once

#include <atomic>

#include "core/sim/closed_loop_system.hpp"
#include "core/sim/run_watch.hpp"
#include "core/sim/simulation_outcome.hpp"
#include "core/sim/simulation_settings.hpp"
#include "core/sim/trajectory_log.hpp"

namespace ctrlbench {

class ContinuousLoop {
 public:
  ContinuousLoop(const SimulationSettings& settings, ClosedLoopSystem& system, TrajectoryLog& log);

  /// \param initial_state [q0; dq0; controller initial state]
  SimulationOutcome run(const OdeState& initial_state, const std::atomic<bool>* stop_requested,
                        RunWatch* watch = nullptr);

 private:
  /// Evaluates the controller at the state reached and logs it with the torque the actuators
  /// deliver for it.
  void log_sample(double t);

  const SimulationSettings& settings_;
  ClosedLoopSystem& system_;
  TrajectoryLog& log_;
  Eigen::Index n_, m_;
  OdeState x_;
  Vector torque_;   ///< commanded by the controller
  Vector applied_;  ///< delivered by the actuators
  Vector state_derivative_, signal_values_;
};

}  // namespace ctrlbench
