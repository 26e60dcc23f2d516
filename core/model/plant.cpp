#include "core/model/plant.hpp"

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
      mass_(Matrix::Zero(model_->dof(), model_->dof())),
      coriolis_(Vector::Zero(model_->dof())),
      gravity_(Vector::Zero(model_->dof())),
      friction_torque_(Vector::Zero(model_->dof())),
      net_torque_(Vector::Zero(model_->dof())),
      zero_(Vector::Zero(model_->dof())),
      bias_(Vector::Zero(model_->dof())),
      cholesky_(model_->dof()) {}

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

void Plant::forward_dynamics(double t, const ConstVectorRef& q, const ConstVectorRef& dq,
                             const ConstVectorRef& tau, VectorRef ddq) const {
  const RigidBodyModel& m = model(t);
  net_torque(dq, tau);
  if (m.forward_dynamics(q, dq, net_torque_, ddq)) return;
  m.mass_matrix(q, mass_);
  // C dq + G is the inverse dynamics at zero acceleration: one recursive pass where the model
  // has one, instead of two.
  if (m.inverse_dynamics(q, dq, zero_, bias_)) {
    ddq = net_torque_ - bias_;
  } else {
    m.coriolis_product(q, dq, dq, coriolis_);
    m.gravity(q, gravity_);
    ddq = net_torque_ - coriolis_ - gravity_;
  }
  cholesky_.compute(mass_);
  cholesky_.solveInPlace(ddq);
}

void Plant::engine_step(double t, VectorRef q, VectorRef dq, const ConstVectorRef& tau) const {
  model(t).engine_step(q, dq, net_torque(dq, tau));
}

double Plant::total_energy(const ConstVectorRef& q, const ConstVectorRef& dq, double t) const {
  const RigidBodyModel& m = model(t);
  m.mass_matrix(q, mass_);
  return 0.5 * dq.dot(mass_ * dq) + m.potential_energy(q);
}

}  // namespace ctrlbench
