// Runs one closed loop over the horizon with Boost.Odeint, in continuous or sampled-data mode, and
// logs it at the log period. Divergence (a non-finite state or torque, or a state beyond the
// configured bound) stops the run and is reported, never thrown.
#pragma once

#include <atomic>
#include <string>
#include <utility>
#include <vector>

#include "core/sim/closed_loop_system.hpp"
#include "core/sim/simulation_settings.hpp"
#include "core/sim/trajectory_log.hpp"

namespace ctrlbench {

struct SimulationOutcome {
  bool diverged = false;
  bool timed_out = false;                 ///< the wall-clock budget ran out first
  bool interrupted = false;               ///< stopped at a log instant because a stop was requested
  double end_time = 0.0;                  ///< horizon, or the time the run was stopped
  std::string reason;                     ///< why it diverged, or what ran out
  std::vector<double> last_finite_state;  ///< [q; dq; xc] before the failing step
  long long rhs_evaluations = 0;
  long long control_updates = 0;  ///< sampled-data mode: controller evaluations
  long long integrator_steps = 0;
};

class Simulator {
 public:
  explicit Simulator(SimulationSettings settings) : settings_(std::move(settings)) {}

  /// \param initial_state [q0; dq0; controller initial state]
  /// \param stop_requested when set (SIGINT, SIGTERM), the run ends at its next log instant with
  /// `interrupted`: read with one relaxed atomic load per log instant, real-time safe.
  SimulationOutcome run(ClosedLoopSystem& system, const OdeState& initial_state, TrajectoryLog& log,
                        const std::atomic<bool>* stop_requested = nullptr) const;

  /// Number of log samples a full run produces (horizon / log period + 1).
  std::size_t expected_samples() const;

  const SimulationSettings& settings() const { return settings_; }

 private:
  SimulationSettings settings_;
};

}  // namespace ctrlbench
