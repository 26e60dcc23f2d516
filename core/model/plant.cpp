#include "core/model/plant.hpp"

#include <limits>
#include <stdexcept>

namespace ctrlbench {

Plant::Plant(std::unique_ptr<RigidBodyModel> truth) : Plant(std::move(truth), std::nullopt) {}

Plant::Plant(std::unique_ptr<RigidBodyModel> truth, std::optional<JointFriction> friction)
    : Plant(std::move(truth), std::move(friction), nullptr, 0.0) {}

Plant::Plant(std::unique_ptr<RigidBodyModel> truth, std::optional<JointFriction> friction,
             std::unique_ptr<RigidBodyModel> with_payload, double payload_time)
    : model_(std::move(truth)),
      friction_(std::move(friction)),
      payload_model_(std::move(with_payload)),
      payload_time_(payload_time),
      direct_(model_->direct_methods()),
      payload_direct_(payload_model_ ? payload_model_->direct_methods() : DirectMethods{}),
      engine_(model_->physics_engine()),
      payload_engine_(payload_model_ ? payload_model_->physics_engine() : nullptr),
      mass_(Matrix::Zero(model_->dof(), model_->dof())),
      coriolis_(Vector::Zero(model_->dof())),
      gravity_(Vector::Zero(model_->dof())),
      friction_torque_(Vector::Zero(model_->dof())),
      net_torque_(Vector::Zero(model_->dof())),
      zero_(Vector::Zero(model_->dof())),
      bias_(Vector::Zero(model_->dof())),
      cholesky_(model_->dof()) {
  if (payload_model_ && (payload_engine_ != nullptr) != (engine_ != nullptr)) {
    throw std::invalid_argument(
        "a plant's model with and without its payload must both be engine-stepped, or neither");
  }
}

Plant::Plant(const Plant& other)
    : Plant(other.model_->clone(), other.friction_,
            other.payload_model_ ? other.payload_model_->clone() : nullptr, other.payload_time_) {}

const Vector& Plant::net_torque(const ConstVectorRef& dq, const ConstVectorRef& tau) const {
  net_torque_ = tau;
  if (friction_) {
    friction_->torque(dq, friction_torque_);
    net_torque_ -= friction_torque_;
  }
  return net_torque_;
}

SolverStatus Plant::forward_dynamics(double t, const ConstVectorRef& q, const ConstVectorRef& dq,
                                     const ConstVectorRef& tau, VectorRef ddq) const {
  const bool carrying = payload_model_ && t >= payload_time_;
  const RigidBodyModel& m = carrying ? *payload_model_ : *model_;
  const DirectMethods& direct = carrying ? payload_direct_ : direct_;
  net_torque(dq, tau);
  if (direct.forward_dynamics) {
    const SolverStatus status = m.forward_dynamics(q, dq, net_torque_, ddq);
    if (!status.ok()) ddq.setConstant(std::numeric_limits<double>::quiet_NaN());
    return status;
  }
  m.mass_matrix(q, mass_);
  // C dq + G is the inverse dynamics at zero acceleration: one recursive pass where the model
  // has one, instead of two.
  if (direct.inverse_dynamics) {
    if (const SolverStatus status = m.inverse_dynamics(q, dq, zero_, bias_); !status.ok()) {
      ddq.setConstant(std::numeric_limits<double>::quiet_NaN());
      return status;
    }
    ddq = net_torque_ - bias_;
  } else {
    m.coriolis_product(q, dq, dq, coriolis_);
    m.gravity(q, gravity_);
    ddq = net_torque_ - coriolis_ - gravity_;
  }
  cholesky_.compute(mass_);
  cholesky_.solveInPlace(ddq);
  return {};
}

void Plant::engine_step(double t, VectorRef q, VectorRef dq, const ConstVectorRef& tau) const {
  const PhysicsEngine& engine = payload_model_ && t >= payload_time_ ? *payload_engine_ : *engine_;
  engine.step(q, dq, net_torque(dq, tau));
}

const LaneCapableModel* Plant::lane_model() const {
  if (payload_model_ || engine_ != nullptr) return nullptr;
  return dynamic_cast<const LaneCapableModel*>(model_.get());
}

double Plant::total_energy(const ConstVectorRef& q, const ConstVectorRef& dq, double t) const {
  const RigidBodyModel& m = model(t);
  m.mass_matrix(q, mass_);
  return 0.5 * dq.dot(mass_ * dq) + m.potential_energy(q);
}

}  // namespace ctrlbench
