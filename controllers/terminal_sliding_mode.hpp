// Nonsingular terminal sliding mode (Feng, Yu and Man, "Non-singular terminal sliding mode
// control of rigid manipulators", Automatica 38(12), 2002):
//   s = e + beta^-1 sig^(p/q)(de),   p, q odd, 1 < p/q < 2
//   u = M0(q) [ ddqd - beta (q/p) sig^(2-p/q)(de) - K sat(s/phi) ] + C0(q,dq) dq + G0(q)
// The exponent 2 - p/q > 0 keeps u finite at de = 0 (the singularity of the classical terminal
// surface). Finite time: reaching plus sliding, t_s = t_r + p/(p-q) beta^(-q/p) |e(t_r)|^(1-q/p),
// which grows with the initial error.
#pragma once

#include "controllers/nominal_dynamics.hpp"
#include "core/control/controller_base.hpp"
#include "core/params/parameter_binding.hpp"

namespace ctrlbench {

class TerminalSlidingModeController final
    : public StatelessController<TerminalSlidingModeController> {
 public:
  std::string name() const override { return "ntsmc"; }
  const ParameterSchema& schema() const override;
  void configure(const nlohmann::json& params, const RigidBodyModel& nominal) override;
  void compute(const ControllerInput& in, ControllerOutput& out) const override;
  SettlingBound declared_bound() const override;
  std::vector<std::string> signal_names() const override;
  void signals(const ControllerInput& in, VectorRef values) const override;

 private:
  static const ParameterBinding<TerminalSlidingModeController>& parameters();
  void sliding_variable(const ControllerInput& in) const;

  long long p_ = 0, q_ = 0;  ///< the exponent p/q as given
  double ratio_ = 0.0;       ///< p/q
  double beta_ = 0.0;
  double phi_ = 0.0;
  Vector k_;
  NominalDynamics nominal_;
  mutable Vector de_, s_, acceleration_;
};

}  // namespace ctrlbench
