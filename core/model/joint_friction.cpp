#include "core/model/joint_friction.hpp"

#include <cmath>

#include "core/params/parameter_binding.hpp"

namespace ctrlbench {
namespace {

const ParameterBinding<JointFriction>& friction_parameters() {
  using F = JointFriction;
  static const auto kParameters =
      ParameterBinding<F>()
          .joint_vector("viscous", &F::viscous, 0.0, Range::at_least(0.0), "N m s/rad",
                        "viscous coefficient b")
          .joint_vector("coulomb", &F::coulomb, 0.0, Range::at_least(0.0), "N m",
                        "Coulomb level Fc")
          .joint_vector("stribeck", &F::stribeck, 0.0, Range::at_least(0.0), "N m",
                        "Stribeck excess Fs (static minus Coulomb)")
          .number("stribeck_velocity", &F::stribeck_velocity, 0.1, Range::greater_than(0.0),
                  "rad/s", "speed vs over which the Stribeck excess decays")
          .number("smoothing_velocity", &F::smoothing_velocity, 1e-2, Range::greater_than(0.0),
                  "rad/s", "v0 of tanh(dq/v0), the smoothed sign of the Coulomb term");
  return kParameters;
}

}  // namespace

const ParameterSchema& JointFriction::schema() { return friction_parameters().schema(); }

JointFriction JointFriction::from_json(const nlohmann::json& params, Eigen::Index) {
  return friction_parameters().values(params);
}

void JointFriction::torque(const ConstVectorRef& dq, VectorRef out) const {
  for (Eigen::Index i = 0; i < dq.size(); ++i) {
    const double ratio = dq[i] / stribeck_velocity;
    out[i] = viscous[i] * dq[i] + (coulomb[i] + stribeck[i] * std::exp(-ratio * ratio)) *
                                      std::tanh(dq[i] / smoothing_velocity);
  }
}

}  // namespace ctrlbench
