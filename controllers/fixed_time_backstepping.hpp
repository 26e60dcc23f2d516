// Singularity-free fixed-time backstepping (the type of Van et al., the APTBC paper's ref. [16];
// docs/controllers.md, `fixed-time`):
//   abar_i = k1 sig^(1-g)(e_i) + k2 sig^(1+g)(e_i),   alpha_i = -abar_i tanh(e_i abar_i / w)
//   z = de - alpha
//   u = M0(q) [ ddqd + alpha' - e - h1 sig^(1-g)(z) - h2 sig^(1+g)(z) - K tanh(z/phi) ]
//       + C0(q,dq) dq + G0(q)
// with alpha' analytic in e and de (controllers/virtual_control.hpp). With V = (|e|^2 + |z|^2)/2,
//   dV/dt <= -a V^(1-g/2) - b V^(1+g/2) + theta,  a = 2^(1-g/2) min(k1,h1), b = 2 n^(-g/2)
//   min(k2,h2)
// and the least bound for symmetric exponents is T_max = pi / (g sqrt(a b)) (Parsegov et al.;
// Aldana-Lopez et al., IJRNC 2019), independent of the initial state.
#pragma once

#include "controllers/nominal_dynamics.hpp"
#include "controllers/virtual_control.hpp"
#include "core/control/controller_base.hpp"
#include "core/params/parameter_binding.hpp"

namespace ctrlbench {

class FixedTimeBacksteppingController final
    : public StatelessController<FixedTimeBacksteppingController> {
 public:
  std::string name() const override { return "fixed-time"; }
  const ParameterSchema& schema() const override;
  void configure(const nlohmann::json& params, const RigidBodyModel& nominal) override;
  void compute(const ControllerInput& in, ControllerOutput& out) const override;
  SettlingBound declared_bound() const override;
  nlohmann::json derived_gains() const override;
  std::vector<std::string> signal_names() const override;
  void signals(const ControllerInput& in, VectorRef values) const override;

  /// T_max = pi / (g sqrt(a b)) for the configured gains.
  double settling_bound() const;

 private:
  struct BoundCoefficients {
    double a;  ///< multiplies V^(1-g/2)
    double b;  ///< multiplies V^(1+g/2)
  };
  static const ParameterBinding<FixedTimeBacksteppingController>& parameters();
  BoundCoefficients bound_coefficients() const;
  void virtual_error(const ControllerInput& in) const;

  VirtualControlGains virtual_gains_{};  ///< k3 = 0: no linear term in this law
  double h1_ = 0.0, h2_ = 0.0, k_ = 0.0, phi_ = 0.0;
  Eigen::Index dof_ = 0;
  NominalDynamics nominal_;
  mutable Vector e_, alpha_, alpha_dot_, z_, acceleration_;
};

}  // namespace ctrlbench
