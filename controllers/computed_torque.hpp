// Computed torque: PD (optionally PID) on the nominal inverse dynamics,
//   u = M0(q) (ddqd - Kd de - Kp e - Ki xi) + C0(q,dq) dq + G0(q),   d xi/dt = e,
// e.g. Spong, Hutchinson and Vidyasagar, "Robot Modeling and Control" (2006), section 8.3.
// On the exact model it gives the linear error dynamics e'' + Kd e' + Kp e (+ Ki xi) = 0:
// asymptotic, no settling-time bound.
#pragma once

#include "controllers/nominal_dynamics.hpp"
#include "core/control/controller_base.hpp"
#include "core/params/parameter_binding.hpp"

namespace ctrlbench {

class ComputedTorqueController final : public CopyableController<ComputedTorqueController> {
 public:
  std::string name() const override { return "computed-torque"; }
  const ParameterSchema& schema() const override;
  void configure(const nlohmann::json& params, const RigidBodyModel& nominal) override;
  /// The integral of e, one state per joint, when any Ki is non-zero; none otherwise.
  Eigen::Index state_size() const override { return integral_ ? kp_.size() : 0; }
  void initial_state(VectorRef state) const override { state.setZero(); }
  void compute(const ControllerInput& in, ControllerOutput& out) const override;
  SettlingBound declared_bound() const override;
  std::vector<std::string> state_names() const override;

 private:
  static const ParameterBinding<ComputedTorqueController>& parameters();

  Vector kp_, kd_, ki_;
  bool integral_ = false;
  NominalDynamics nominal_;
  mutable Vector acceleration_;
};

}  // namespace ctrlbench
