// PD with gravity compensation (Takegaki and Arimoto, "A new feedback method for dynamic control
// of manipulators", ASME J. Dyn. Syst. Meas. Control 103(2), 1981):
//   pd:      u = -Kp e - Kd de + G0(q)
// and PD+ (Paden and Panja, "Globally asymptotically stable 'PD+' controller for robot
// manipulators", Int. J. Control 47(6), 1988):
//   pd-plus: u = M0(q) ddqd + C0(q,dq) dqd + G0(q) - Kp e - Kd de
// Both converge asymptotically (no settling-time bound). Under a mass mismatch the plain PD leaves
// an error floor of about Kp^-1 Delta G.
#pragma once

#include "controllers/nominal_dynamics.hpp"
#include "core/control/controller_base.hpp"
#include "core/params/parameter_binding.hpp"

namespace ctrlbench {

class PdController final : public StatelessController<PdController> {
 public:
  enum class Form { kGravityCompensation, kPdPlus };

  explicit PdController(Form form = Form::kGravityCompensation) : form_(form) {}

  std::string name() const override { return form_ == Form::kPdPlus ? "pd-plus" : "pd"; }
  const ParameterSchema& schema() const override;
  void configure(const nlohmann::json& params, const RigidBodyModel& nominal) override;
  void compute(const ControllerInput& in, ControllerOutput& out) const override;
  SettlingBound declared_bound() const override;

 private:
  static const ParameterBinding<PdController>& parameters();

  Form form_;
  Vector kp_, kd_;
  NominalDynamics nominal_;
};

}  // namespace ctrlbench
