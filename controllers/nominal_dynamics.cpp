#include "controllers/nominal_dynamics.hpp"

#include <limits>

namespace ctrlbench {

NominalDynamics::NominalDynamics(const NominalDynamics& other)
    : model_(other.model_ ? other.model_->clone() : nullptr),
      direct_inverse_dynamics_(other.direct_inverse_dynamics_),
      direct_reference_velocity_(other.direct_reference_velocity_),
      mass_(other.mass_),
      coriolis_(other.coriolis_),
      gravity_(other.gravity_) {}

NominalDynamics& NominalDynamics::operator=(const NominalDynamics& other) {
  if (this != &other) *this = NominalDynamics(other);
  return *this;
}

void NominalDynamics::configure(const RigidBodyModel& nominal) {
  model_ = nominal.clone();
  direct_inverse_dynamics_ = nominal.direct_methods().inverse_dynamics;
  direct_reference_velocity_ = nominal.direct_methods().inverse_dynamics_with_reference_velocity;
  const Eigen::Index n = nominal.dof();
  mass_ = Matrix::Zero(n, n);
  coriolis_ = Vector::Zero(n);
  gravity_ = Vector::Zero(n);
}

void NominalDynamics::inverse_dynamics_with_reference_velocity(const ConstVectorRef& q,
                                                               const ConstVectorRef& dq,
                                                               const ConstVectorRef& a,
                                                               const ConstVectorRef& v,
                                                               VectorRef tau) const {
  if (direct_reference_velocity_) {  // one modified recursive Newton-Euler pass
    if (!model_->inverse_dynamics_with_reference_velocity(q, dq, a, v, tau).ok()) {
      tau.setConstant(std::numeric_limits<double>::quiet_NaN());
    }
    return;
  }
  model_->mass_matrix(q, mass_);
  model_->coriolis_product(q, dq, v, coriolis_);
  model_->gravity(q, gravity_);
  tau.noalias() = mass_ * a;
  tau += coriolis_ + gravity_;
}

void NominalDynamics::inverse_dynamics(const ConstVectorRef& q, const ConstVectorRef& dq,
                                       const ConstVectorRef& a, VectorRef tau) const {
  if (!direct_inverse_dynamics_) {
    inverse_dynamics_with_reference_velocity(q, dq, a, dq, tau);
  } else if (!model_->inverse_dynamics(q, dq, a, tau).ok()) {
    // compute() cannot report, and the separate terms would hide the failure: a non-finite torque
    // ends the run.
    tau.setConstant(std::numeric_limits<double>::quiet_NaN());
  }
}

void NominalDynamics::gravity(const ConstVectorRef& q, VectorRef tau) const {
  model_->gravity(q, tau);
}

}  // namespace ctrlbench
