// Runs one closed loop over the horizon with Boost.Odeint, in continuous mode
// (core/sim/continuous_loop.hpp) or sampled-data mode (core/sim/sampled_data_loop.hpp), and logs
// it at the log period. Divergence (a non-finite state or torque, or a state beyond the configured
// bound), a model's solver failure, the wall-clock budget and a stop request end the run with a
// status in the outcome, never an exception.
#pragma once

#include <atomic>
#include <utility>

#include "core/sim/closed_loop_system.hpp"
#include "core/sim/run_watch.hpp"
#include "core/sim/simulation_outcome.hpp"
#include "core/sim/simulation_settings.hpp"
#include "core/sim/trajectory_log.hpp"

namespace ctrlbench {

class Simulator {
 public:
  explicit Simulator(SimulationSettings settings) : settings_(std::move(settings)) {}

  /// \param initial_state [q0; dq0; controller initial state]
  /// \param stop_requested when set (SIGINT, SIGTERM), the run ends at its next log instant with
  /// status kInterrupted: read with one relaxed atomic load per log instant, real-time safe.
  /// \param watch when given, asked after each logged sample; it may end the run early with
  /// status kStopped (core/sim/run_watch.hpp).
  SimulationOutcome run(ClosedLoopSystem& system, const OdeState& initial_state, TrajectoryLog& log,
                        const std::atomic<bool>* stop_requested = nullptr,
                        RunWatch* watch = nullptr) const;

  /// Number of log samples a full run produces (horizon / log period + 1).
  std::size_t expected_samples() const;

  const SimulationSettings& settings() const { return settings_; }

 private:
  SimulationSettings settings_;
};

}  // namespace ctrlbench
