#include "controllers/computed_torque.hpp"

namespace ctrlbench {

const ParameterBinding<ComputedTorqueController>& ComputedTorqueController::parameters() {
  using Self = ComputedTorqueController;
  static const auto kParameters =
      ParameterBinding<Self>()
          .joint_vector("kp", &Self::kp_, 9.0, Range::greater_than(0.0), "1/s^2",
                        "proportional gain, wn^2 (default: wn = 3 rad/s)")
          .joint_vector("kd", &Self::kd_, 6.0, Range::greater_than(0.0), "1/s",
                        "derivative gain, 2 zeta wn (default: zeta = 1)")
          .joint_vector("ki", &Self::ki_, 0.0, Range::at_least(0.0), "1/s^3",
                        "integral gain (0: none)");
  return kParameters;
}

const ParameterSchema& ComputedTorqueController::schema() const { return parameters().schema(); }

void ComputedTorqueController::configure(const nlohmann::json& params,
                                         const RigidBodyModel& nominal) {
  parameters().assign(params, *this);
  integral_ = (ki_.array() != 0.0).any();
  nominal_.configure(nominal);
  acceleration_ = Vector::Zero(nominal.dof());
}

void ComputedTorqueController::compute(const ControllerInput& in, ControllerOutput& out) const {
  const auto e = (in.q - in.reference.qd).array();
  const auto de = (in.dq - in.reference.dqd).array();
  acceleration_.array() = in.reference.ddqd.array() - kd_.array() * de - kp_.array() * e;
  if (integral_) {
    acceleration_.array() -= ki_.array() * in.state.array();
    out.state_derivative = in.q - in.reference.qd;
  }
  nominal_.inverse_dynamics(in.q, in.dq, acceleration_, out.torque);
}

SettlingBound ComputedTorqueController::declared_bound() const {
  return {SettlingBound::Kind::kNone, std::nullopt,
          "exact model: linear error dynamics e'' + Kd e' + Kp e = 0, exponential convergence"};
}

std::vector<std::string> ComputedTorqueController::state_names() const {
  return indexed_names("integral_e", state_size());
}

}  // namespace ctrlbench

CTRLBENCH_REGISTER_CONTROLLER(ctrlbench::ComputedTorqueController, "computed-torque",
                              "PD/PID on the nominal inverse dynamics")
