#include "controllers/pd.hpp"

namespace ctrlbench {

const ParameterBinding<PdController>& PdController::parameters() {
  using Self = PdController;
  static const auto kParameters =
      ParameterBinding<Self>()
          .joint_vector("kp", &Self::kp_, 60.0, Range::greater_than(0.0), "N m/rad",
                        "proportional gain")
          .joint_vector("kd", &Self::kd_, 30.0, Range::greater_than(0.0), "N m s/rad",
                        "derivative gain");
  return kParameters;
}

const ParameterSchema& PdController::schema() const { return parameters().schema(); }

void PdController::configure(const nlohmann::json& params, const RigidBodyModel& nominal) {
  parameters().assign(params, *this);
  nominal_.configure(nominal);
}

void PdController::compute(const ControllerInput& in, ControllerOutput& out) const {
  if (form_ == Form::kPdPlus) {
    nominal_.inverse_dynamics_with_reference_velocity(in.q, in.dq, in.reference.ddqd,
                                                      in.reference.dqd, out.torque);
  } else {
    nominal_.gravity(in.q, out.torque);
  }
  out.torque.array() -= kp_.array() * (in.q - in.reference.qd).array() +
                        kd_.array() * (in.dq - in.reference.dqd).array();
}

SettlingBound PdController::declared_bound() const {
  return {SettlingBound::Kind::kNone, std::nullopt,
          form_ == Form::kPdPlus ? "Paden and Panja 1988: global asymptotic tracking"
                                 : "Takegaki and Arimoto 1981: asymptotic regulation"};
}

}  // namespace ctrlbench

CTRLBENCH_REGISTER_CONTROLLER(ctrlbench::PdController, "pd",
                              "PD with gravity compensation (Takegaki and Arimoto 1981)")
CTRLBENCH_REGISTER_CONTROLLER_FACTORY("pd-plus", "PD+ (Paden and Panja 1988)",
                                      []() -> std::unique_ptr<ctrlbench::Controller> {
                                        return std::make_unique<ctrlbench::PdController>(
                                            ctrlbench::PdController::Form::kPdPlus);
                                      })
