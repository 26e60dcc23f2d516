#include "core/sim/sensor_model.hpp"

#include <cmath>
#include <numbers>

namespace ctrlbench {
namespace {

Vector noise_per_joint(const std::vector<double>& values, Eigen::Index dof) {
  if (values.empty()) return Vector::Zero(dof);
  return Eigen::Map<const Vector>(values.data(), dof);
}

}  // namespace

SensorModel::SensorModel(const SensorSettings& settings, Eigen::Index dof, double control_period)
    : settings_(settings),
      period_(control_period),
      filter_gain_(control_period / (control_period + 1.0 / (2.0 * std::numbers::pi *
                                                             settings.velocity_filter_cutoff))),
      rng_(settings.seed),
      position_noise_(noise_per_joint(settings.position_noise, dof)),
      velocity_noise_(noise_per_joint(settings.velocity_noise, dof)),
      q_now_(Vector::Zero(dof)),
      dq_now_(Vector::Zero(dof)),
      q_previous_(Vector::Zero(dof)),
      filtered_velocity_(Vector::Zero(dof)),
      history_(Matrix::Zero(settings.delay_periods + 1, 2 * dof)) {}

void SensorModel::measure(const ConstVectorRef& q, const ConstVectorRef& dq, VectorRef q_measured,
                          VectorRef dq_measured) {
  const Eigen::Index n = q.size();
  for (Eigen::Index i = 0; i < n; ++i) {
    double value = q[i];
    if (position_noise_[i] > 0.0) value += position_noise_[i] * normal_(rng_);
    if (settings_.position_resolution > 0.0) {
      value = settings_.position_resolution * std::round(value / settings_.position_resolution);
    }
    q_now_[i] = value;
  }
  if (settings_.velocity == VelocitySource::kFiniteDifference) {
    if (count_ == 0) {
      filtered_velocity_.setZero();  // no previous sample: the filter starts at rest
    } else {
      filtered_velocity_ += filter_gain_ * ((q_now_ - q_previous_) / period_ - filtered_velocity_);
    }
    dq_now_ = filtered_velocity_;
    q_previous_ = q_now_;
  } else {
    for (Eigen::Index i = 0; i < n; ++i) {
      dq_now_[i] = dq[i] + (velocity_noise_[i] > 0.0 ? velocity_noise_[i] * normal_(rng_) : 0.0);
    }
  }
  // Ring buffer: write this period's sample, read the one `delay` periods old (the oldest one
  // available during the first periods).
  const Eigen::Index rows = history_.rows();
  const Eigen::Index write = static_cast<Eigen::Index>(count_ % rows);
  history_.row(write).head(n) = q_now_.transpose();
  history_.row(write).tail(n) = dq_now_.transpose();
  const long long oldest = std::max<long long>(0, count_ - settings_.delay_periods);
  const Eigen::Index read = static_cast<Eigen::Index>(oldest % rows);
  q_measured = history_.row(read).head(n).transpose();
  dq_measured = history_.row(read).tail(n).transpose();
  ++count_;
}

}  // namespace ctrlbench
