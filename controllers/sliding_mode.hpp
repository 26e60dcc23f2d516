// Sliding-mode control in the Slotine-Li form (Slotine and Li, "Applied Nonlinear Control",
// Prentice Hall 1991, sections 7.4 and 9.3):
//   s = de + Lambda e,  dqr = dqd - Lambda e,  ddqr = ddqd - Lambda de
//   u = M0(q) ddqr + C0(q,dq) dqr + G0(q) - KD s - K sat(s/phi)      (or tanh(s/phi))
// The boundary layer phi trades chattering for an error of about phi/lambda; the reaching
// condition needs K_i >= |rho_i| + eta. Convergence on the surface is exponential: no settling
// bound.
#pragma once

#include "controllers/nominal_dynamics.hpp"
#include "core/control/controller_base.hpp"
#include "core/params/parameter_binding.hpp"

namespace ctrlbench {

class SlidingModeController final : public StatelessController<SlidingModeController> {
 public:
  std::string name() const override { return "smc"; }
  const ParameterSchema& schema() const override;
  void configure(const nlohmann::json& params, const RigidBodyModel& nominal) override;
  void compute(const ControllerInput& in, ControllerOutput& out) const override;
  SettlingBound declared_bound() const override;
  std::vector<std::string> signal_names() const override;
  void signals(const ControllerInput& in, VectorRef values) const override;

 private:
  enum class BoundaryLayer { kSat, kTanh };
  static constexpr NameTable<BoundaryLayer, 2> kBoundaryLayerNames{
      {{BoundaryLayer::kSat, "sat"}, {BoundaryLayer::kTanh, "tanh"}}};
  static const ParameterBinding<SlidingModeController>& parameters();
  void sliding_variable(const ControllerInput& in) const;

  Vector lambda_, k_, kd_;
  double phi_ = 0.0;
  BoundaryLayer boundary_layer_ = BoundaryLayer::kSat;
  NominalDynamics nominal_;
  mutable Vector e_, s_, velocity_, acceleration_;
};

}  // namespace ctrlbench
