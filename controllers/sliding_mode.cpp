#include "controllers/sliding_mode.hpp"

#include <cmath>

#include "core/math/sig.hpp"

namespace ctrlbench {

const ParameterBinding<SlidingModeController>& SlidingModeController::parameters() {
  using Self = SlidingModeController;
  static const auto kParameters =
      ParameterBinding<Self>()
          .joint_vector("lambda", &Self::lambda_, 5.0, Range::greater_than(0.0), "1/s",
                        "surface slope Lambda")
          .joint_vector("k", &Self::k_, 8.0, Range::at_least(0.0), "N m", "switching gain K")
          .joint_vector("kd", &Self::kd_, 0.0, Range::at_least(0.0), "N m s/rad",
                        "linear gain KD on s")
          .number("phi", &Self::phi_, 0.02, Range::greater_than(0.0), "rad/s",
                  "boundary-layer width")
          .choice("boundary_layer", &Self::boundary_layer_, kBoundaryLayerNames,
                  BoundaryLayer::kSat, "smoothing of sign(s): sat(s/phi) or tanh(s/phi)");
  return kParameters;
}

const ParameterSchema& SlidingModeController::schema() const { return parameters().schema(); }

void SlidingModeController::configure(const nlohmann::json& params, const RigidBodyModel& nominal) {
  parameters().assign(params, *this);
  nominal_.configure(nominal);
  for (Vector* v : {&e_, &s_, &velocity_, &acceleration_}) *v = Vector::Zero(nominal.dof());
}

void SlidingModeController::sliding_variable(const ControllerInput& in) const {
  e_ = in.q - in.reference.qd;
  s_.array() = (in.dq - in.reference.dqd).array() + lambda_.array() * e_.array();
}

void SlidingModeController::compute(const ControllerInput& in, ControllerOutput& out) const {
  sliding_variable(in);
  velocity_.array() = in.reference.dqd.array() - lambda_.array() * e_.array();  // dqr
  acceleration_.array() =
      in.reference.ddqd.array() - lambda_.array() * (in.dq - in.reference.dqd).array();  // ddqr
  nominal_.inverse_dynamics_with_reference_velocity(in.q, in.dq, acceleration_, velocity_,
                                                    out.torque);
  for (Eigen::Index i = 0; i < s_.size(); ++i) {
    const double layer =
        boundary_layer_ == BoundaryLayer::kTanh ? std::tanh(s_[i] / phi_) : sat(s_[i] / phi_);
    out.torque[i] -= kd_[i] * s_[i] + k_[i] * layer;
  }
}

SettlingBound SlidingModeController::declared_bound() const {
  return {SettlingBound::Kind::kNone, std::nullopt,
          "Slotine and Li 1991: finite reaching time, exponential convergence on the surface, "
          "|e| of about phi/lambda inside the boundary layer"};
}

std::vector<std::string> SlidingModeController::signal_names() const {
  return indexed_names("s", s_.size());
}

void SlidingModeController::signals(const ControllerInput& in, VectorRef values) const {
  sliding_variable(in);
  values = s_;
}

}  // namespace ctrlbench

CTRLBENCH_REGISTER_CONTROLLER(ctrlbench::SlidingModeController, "smc",
                              "sliding mode, Slotine-Li form, sat or tanh boundary layer")
