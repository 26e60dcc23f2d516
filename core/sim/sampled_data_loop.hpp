// Sampled-data mode, as a discrete controller on a robot runs: at every control instant the
// sensors measure the joints (core/sim/sensor_model.hpp), the controller computes a torque from
// what they measured, and the actuators hold it (core/sim/actuator.hpp) while the plant is
// integrated, or stepped by its physics engine, to the next instant. The controller state
// advances by one forward-Euler step per period. Log instants fall between control instants or
// on them.
#pragma once

#include <atomic>
#include <optional>

#include "core/sim/closed_loop_system.hpp"
#include "core/sim/integrator.hpp"
#include "core/sim/run_monitor.hpp"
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

  // The same run one event interval at a time, for a caller that integrates the plant itself
  // (core/sim/lockstep_loop.hpp): begin(), then, until an outcome comes back, integrate state()
  // from time() to next_event_time() and call end_interval(). run() is these calls with the
  // loop's own integrator.

  /// \brief The start: the first control update and log sample; an outcome if the run ends
  /// there. `shared_by`: the runs of its lockstep group (RunMonitor).
  std::optional<SimulationOutcome> begin(const OdeState& initial_state,
                                         const std::atomic<bool>* stop_requested,
                                         RunWatch* watch = nullptr, int shared_by = 1);
  double time() const { return t_; }
  /// The next log or control instant: where the integration of this interval ends.
  double next_event_time() const;
  /// [q; dq; controller state] now; the caller integrates its q and dq.
  OdeState& state() { return x_; }
  /// The run's integrator, which the caller tells of each step it takes (its counts and last
  /// sound state go into the outcome).
  Integrator& integrator() { return *integrator_; }
  /// state() has reached next_event_time(): the control update and log sample due there; an
  /// outcome if the run ends.
  std::optional<SimulationOutcome> end_interval();
  /// The integration of the interval failed: the outcome.
  SimulationOutcome fail(IntegrationFailure failure) const;

 private:
  /// xc += Tc d(xc)/dt, with the derivative of the last control instant.
  void advance_controller_state();
  /// Measures the joints, evaluates the controller on the measurement and hands its torque to
  /// the actuators.
  void control_update(double t);
  /// Logs the true state with the held torque and the last commanded one.
  void log_sample(double t);
  /// The next log instant and the next control instant (infinity past the last).
  struct EventTimes {
    double log;
    double control;
  };
  EventTimes event_times() const;

  const SimulationSettings& settings_;
  ClosedLoopSystem& system_;
  TrajectoryLog& log_;
  Eigen::Index n_, m_;
  SensorModel sensor_;
  OdeState x_;
  OdeState measured_;  ///< what the controller sees: the sensors' q~, dq~ and its own state
  Vector torque_;      ///< commanded at the last control instant
  Vector state_derivative_, signal_values_;
  std::optional<Integrator> integrator_;
  std::optional<RunMonitor> monitor_;
  // The events: log instants k * log_period and control instants j * control_period, formed
  // from integer counters, never accumulated.
  long long log_count_ = 0;
  long long control_count_ = 0;
  long long next_log_ = 1;
  long long next_control_ = 1;
  double coincide_ = 0.0;
  double t_ = 0.0;
};

}  // namespace ctrlbench
