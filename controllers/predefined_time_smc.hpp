// Two-stage predefined-time sliding mode (after Sanchez-Torres et al., "A class of predefined-time
// stable dynamical systems", IMA J. Math. Control Inf. 35, 2018; Munoz-Vazquez et al.,
// "Predefined-time robust stabilization of robotic manipulators", IEEE/ASME TMech 24(3), 2019),
// with the C1 patch of docs/controllers.md, `pt-smc`:
//   c_j = pi / (2 g Tc_j)
//   s = de + Phi(e),   Phi(e) = c1 [ f(e) + sig^(1+g)(e) ]
//   f(e) = sig^(1-g)(e) for |e| >= eps,  (1+g) eps^-g e - g eps^(-1-g) e |e| for |e| < eps
//   u = M0(q) [ ddqd - Phi'(e) de - c2 (sig^(1-g)(s) + sig^(1+g)(s)) - K tanh(s/phi) ]
//       + C0(q,dq) dq + G0(q)
// s reaches 0 within Tc2, then e reaches the eps patch within Tc1 (when K >= |rho|): the bound is
// Tc1 + Tc2 whatever the initial state.
#pragma once

#include "core/math/sig.hpp"

#include "controllers/nominal_dynamics.hpp"
#include "core/control/controller_base.hpp"
#include "core/params/parameter_binding.hpp"

namespace ctrlbench {

class PredefinedTimeSmcController final : public StatelessController<PredefinedTimeSmcController> {
 public:
  std::string name() const override { return "pt-smc"; }
  const ParameterSchema& schema() const override;
  void configure(const nlohmann::json& params, const RigidBodyModel& nominal) override;
  void compute(const ControllerInput& in, ControllerOutput& out) const override;
  SettlingBound declared_bound() const override;
  nlohmann::json derived_gains() const override;
  std::vector<std::string> signal_names() const override;
  void signals(const ControllerInput& in, VectorRef values) const override;

  /// Phi(e) and Phi'(e) of the patched surface, per joint (public for tests).
  double surface(double e) const { return surface(e, sig_pair(e, gamma_)); }
  double surface_slope(double e) const { return surface_slope(e, sig_pair(e, gamma_)); }

 private:
  static const ParameterBinding<PredefinedTimeSmcController>& parameters();
  void sliding_variable(const ControllerInput& in) const;

  // The same from the powers sig_pair(e, gamma), formed once per joint and update.
  double surface(double e, const SigPair& powers) const;
  double surface_slope(double e, const SigPair& powers) const;

  double tc1_ = 0.0, tc2_ = 0.0, gamma_ = 0.0, eps_ = 0.0, k_ = 0.0, phi_ = 0.0;
  double eps_power_ = 0.0;           ///< eps^-g, formed in configure()
  double eps_power_over_eps_ = 0.0;  ///< eps^(-1-g)
  double inverse_phi_ = 0.0;         ///< 1 / phi
  double c1_ = 0.0, c2_ = 0.0;
  NominalDynamics nominal_;
  mutable Vector e_, de_, s_, acceleration_;
  mutable Vector e_low_, e_high_;  ///< sig^(1-g)(e), sig^(1+g)(e) of the last sliding_variable()
};

}  // namespace ctrlbench
