// Sampled-data mode, as a discrete controller on a robot runs: at every control instant the
// sensors measure the joints (core/sim/sensor_model.hpp), the controller computes a torque from
// what they measured, and the actuators hold it (core/sim/actuator.hpp) while the plant is
// integrated, or stepped by its physics engine, to the next instant. The controller state
// advances by one forward-Euler step per period. Log instants fall between control instants or
// on them.
#pragma once

#include <atomic>

#include "core/sim/closed_loop_system.hpp"
#include "core/sim/run_watch.hpp"
#include "core/sim/sensor_model.hpp"
#include "core/sim/simulation_outcome.hpp"
#include "core/sim/simulation_settings.hpp"
#include "core/sim/trajectory_log.hpp"

namespace ctrlbench {

class SampledDataLoop {
 public:
  SampledDataLoop(const SimulationSettings& settings, ClosedLoopSystem& system, TrajectoryLog& log);

  /// \param initial_state [q0; dq0; controller initial state]
  SimulationOutcome run(const OdeState& initial_state, const std::atomic<bool>* stop_requested,
                        RunWatch* watch = nullptr);

 private:
  /// xc += Tc d(xc)/dt, with the derivative of the last control instant.
  void advance_controller_state();
  /// Measures the joints, evaluates the controller on the measurement and hands its torque to
  /// the actuators.
  void control_update(double t);
  /// Logs the true state with the held torque and the last commanded one.
  void log_sample(double t);

  const SimulationSettings& settings_;
  ClosedLoopSystem& system_;
  TrajectoryLog& log_;
  Eigen::Index n_, m_;
  SensorModel sensor_;
  OdeState x_;
  OdeState measured_;  ///< what the controller sees: the sensors' q~, dq~ and its own state
  Vector torque_;      ///< commanded at the last control instant
  Vector state_derivative_, signal_values_;
};

}  // namespace ctrlbench
