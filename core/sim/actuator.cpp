#include "core/sim/actuator.hpp"

#include <stdexcept>

namespace ctrlbench {
namespace {

/// `values` (one per joint, or none) times `scale`.
Vector limit_per_joint(const std::vector<double>& values, Eigen::Index dof, double scale = 1.0) {
  const auto count = static_cast<Eigen::Index>(values.size());
  if (count != 0 && count != dof) {
    throw std::invalid_argument("an actuator limit needs one value per joint");
  }
  return scale * Eigen::Map<const Vector>(values.data(), count);
}

}  // namespace

Actuator::Actuator(Eigen::Index dof)
    : target_(Vector::Zero(dof)), held_(Vector::Zero(dof)), delivered_(Vector::Zero(dof)) {}

Actuator::Actuator(Eigen::Index dof, const SimulationSettings& settings)
    : torque_limit_(limit_per_joint(settings.torque_limit, dof)),
      max_step_(limit_per_joint(settings.torque_rate_limit, dof, settings.control_period)),
      target_(Vector::Zero(dof)),
      held_(Vector::Zero(dof)),
      delivered_(Vector::Zero(dof)) {}

void Actuator::saturate(const ConstVectorRef& commanded, VectorRef delivered) const {
  if (torque_limit_.size() == 0) {
    delivered = commanded;
  } else {
    delivered = commanded.cwiseMax(-torque_limit_).cwiseMin(torque_limit_);
  }
}

void Actuator::hold(const ConstVectorRef& commanded) {
  saturate(commanded, target_);
  if (max_step_.size() == 0) {
    held_ = target_;
  } else {
    held_ += (target_ - held_).cwiseMax(-max_step_).cwiseMin(max_step_);
  }
  saturate(held_, delivered_);
}

}  // namespace ctrlbench
