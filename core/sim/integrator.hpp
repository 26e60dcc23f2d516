// Integrates the closed loop over one event interval (to the next log or control instant): RK4
// with fixed steps, Dormand-Prince with error control, or the plant's own physics engine. After
// every step it checks the state (finite, within max_state_norm) and the plant model's solver,
// and keeps the state before the step, so a failing run reports the last sound state.
#pragma once

#include <optional>
#include <string>

#include "core/sim/closed_loop_system.hpp"
#include "core/sim/odeint.hpp"
#include "core/sim/simulation_outcome.hpp"
#include "core/sim/simulation_settings.hpp"

namespace ctrlbench {

/// Why an interval ended before its end time.
struct IntegrationFailure {
  RunStatus status;  ///< kDiverged, or kError when a model could not be evaluated
  double time;       ///< s
  std::string reason;
};

/// Why `x` is not a sound state (a non-finite entry, or max |x_i| over `bound`), or nullopt.
std::optional<std::string> state_fault(const OdeState& x, double bound);

class Integrator {
 public:
  /// \param initial_state the state the run starts from: the last sound one until a step is taken
  Integrator(const SimulationSettings& settings, ClosedLoopSystem& system,
             const OdeState& initial_state);

  /// \brief Advances x from t_begin to t_end (an event time, landed on exactly).
  std::optional<IntegrationFailure> advance(OdeState& x, double t_begin, double t_end);

  /// The state before the last step taken.
  const OdeState& last_finite_state() const { return last_finite_; }

  // The bookkeeping and checks of one fixed step (RK4 or engine), for advance() and for a caller
  // that integrates x itself (core/sim/lockstep_loop.hpp): step_begins before the step,
  // step_ended after it.
  void step_begins(const OdeState& x) { last_finite_ = x; }
  std::optional<IntegrationFailure> step_ended(const OdeState& x, double t_start, double t_end) {
    ++steps_;
    return check_step(x, t_start, t_end);
  }
  long long steps() const { return steps_; }

 private:
  std::optional<IntegrationFailure> advance_engine(OdeState& x, double t_begin, double t_end);
  std::optional<IntegrationFailure> advance_rk4(OdeState& x, double t_begin, double t_end);
  std::optional<IntegrationFailure> advance_dopri5(OdeState& x, double t_begin, double t_end);
  /// The plant model's solver failure in the step from t_start, if any.
  std::optional<IntegrationFailure> model_failure(double t_start) const;
  /// After a step from t_start to t_end: the model's failure, or the state's fault.
  std::optional<IntegrationFailure> check_step(const OdeState& x, double t_start,
                                               double t_end) const;

  const SimulationSettings& settings_;
  ClosedLoopSystem& system_;
  OdeState last_finite_;
  long long steps_ = 0;        ///< accepted steps
  double step_;                ///< Dormand-Prince: the next step to try
  long long tried_steps_ = 0;  ///< Dormand-Prince tries, accepted or rejected
  boost::numeric::odeint::runge_kutta4<OdeState> rk4_;
  boost::numeric::odeint::controlled_runge_kutta<
      boost::numeric::odeint::runge_kutta_dopri5<OdeState>>
      dopri5_;
};

}  // namespace ctrlbench
