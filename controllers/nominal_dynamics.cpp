#include "controllers/nominal_dynamics.hpp"

namespace ctrlbench {

NominalDynamics::NominalDynamics(const NominalDynamics& other)
    : model_(other.model_ ? other.model_->clone() : nullptr),
      mass_(other.mass_),
      coriolis_(other.coriolis_),
      gravity_(other.gravity_) {}

NominalDynamics& NominalDynamics::operator=(const NominalDynamics& other) {
  if (this != &other) *this = NominalDynamics(other);
  return *this;
}

void NominalDynamics::configure(const RigidBodyModel& nominal) {
  model_ = nominal.clone();
  const Eigen::Index n = nominal.dof();
  mass_ = Matrix::Zero(n, n);
  coriolis_ = Vector::Zero(n);
  gravity_ = Vector::Zero(n);
}

void NominalDynamics::inverse_dynamics(const ConstVectorRef& q, const ConstVectorRef& dq,
                                       const ConstVectorRef& a, const ConstVectorRef& v,
                                       VectorRef tau) const {
  model_->mass_matrix(q, mass_);
  model_->coriolis_product(q, dq, v, coriolis_);
  model_->gravity(q, gravity_);
  tau.noalias() = mass_ * a;
  tau += coriolis_ + gravity_;
}

void NominalDynamics::inverse_dynamics(const ConstVectorRef& q, const ConstVectorRef& dq,
                                       const ConstVectorRef& a, VectorRef tau) const {
  if (model_->inverse_dynamics(q, dq, a, tau)) return;
  inverse_dynamics(q, dq, a, dq, tau);
}

void NominalDynamics::gravity(const ConstVectorRef& q, VectorRef tau) const {
  model_->gravity(q, tau);
}

}  // namespace ctrlbench
