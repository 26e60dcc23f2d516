#include "controllers/fixed_time_backstepping.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/math/sig.hpp"

namespace ctrlbench {

const ParameterBinding<FixedTimeBacksteppingController>&
FixedTimeBacksteppingController::parameters() {
  using Self = FixedTimeBacksteppingController;
  using Gains = VirtualControlGains;
  static const auto kParameters =
      ParameterBinding<Self>()
          .number("k1", &Self::virtual_gains_, &Gains::k1, 3.5, Range::greater_than(0.0), "",
                  "virtual-control gain on sig^(1-g)(e)")
          .number("k2", &Self::virtual_gains_, &Gains::k2, 0.7, Range::greater_than(0.0), "",
                  "virtual-control gain on sig^(1+g)(e)")
          .number("h1", &Self::h1_, 3.5, Range::greater_than(0.0), "",
                  "control gain on sig^(1-g)(z)")
          .number("h2", &Self::h2_, 0.7, Range::greater_than(0.0), "",
                  "control gain on sig^(1+g)(z)")
          .number("gamma", &Self::virtual_gains_, &Gains::gamma, 5.0 / 13.0, Range::open(0.0, 1.0),
                  "", "power exponent")
          .number("varpi", &Self::virtual_gains_, &Gains::varpi, 1e-5, Range::greater_than(0.0), "",
                  "tanh width of the virtual control")
          .number("k", &Self::k_, 1.0, Range::at_least(0.0), "rad/s^2",
                  "robust gain K on tanh(z/phi)")
          .number("phi", &Self::phi_, 0.02, Range::greater_than(0.0), "rad/s",
                  "width of tanh(z/phi)");
  return kParameters;
}

const ParameterSchema& FixedTimeBacksteppingController::schema() const {
  return parameters().schema();
}

void FixedTimeBacksteppingController::configure(const nlohmann::json& params,
                                                const RigidBodyModel& nominal) {
  parameters().assign(params, *this);
  dof_ = nominal.dof();
  nominal_.configure(nominal);
  for (Vector* v : {&e_, &alpha_, &alpha_dot_, &z_, &acceleration_}) *v = Vector::Zero(dof_);
}

void FixedTimeBacksteppingController::virtual_error(const ControllerInput& in) const {
  e_ = in.q - in.reference.qd;
  for (Eigen::Index i = 0; i < e_.size(); ++i) {
    const double de = in.dq[i] - in.reference.dqd[i];
    const VirtualControl vc = virtual_control_with_rate(e_[i], de, virtual_gains_);
    alpha_[i] = vc.alpha;
    alpha_dot_[i] = vc.alpha_dot;
    z_[i] = de - vc.alpha;
  }
}

void FixedTimeBacksteppingController::compute(const ControllerInput& in,
                                              ControllerOutput& out) const {
  virtual_error(in);
  const double g = virtual_gains_.gamma;
  for (Eigen::Index i = 0; i < z_.size(); ++i) {
    const double z = z_[i];
    const SigPair powers = sig_pair(z, g);
    acceleration_[i] = in.reference.ddqd[i] + alpha_dot_[i] - e_[i] - h1_ * powers.low -
                       h2_ * powers.high - k_ * std::tanh(z / phi_);
  }
  nominal_.inverse_dynamics(in.q, in.dq, acceleration_, out.torque);
}

FixedTimeBacksteppingController::BoundCoefficients
FixedTimeBacksteppingController::bound_coefficients() const {
  const double g = virtual_gains_.gamma;
  return {std::pow(2.0, 1.0 - g / 2.0) * std::min(virtual_gains_.k1, h1_),
          2.0 * std::pow(static_cast<double>(dof_), -g / 2.0) * std::min(virtual_gains_.k2, h2_)};
}

double FixedTimeBacksteppingController::settling_bound() const {
  const auto [a, b] = bound_coefficients();
  return std::numbers::pi / (virtual_gains_.gamma * std::sqrt(a * b));
}

SettlingBound FixedTimeBacksteppingController::declared_bound() const {
  return {SettlingBound::Kind::kFixed, settling_bound(),
          "T_max = pi / (g sqrt(a b)), a = 2^(1-g/2) min(k1,h1), b = 2 n^(-g/2) min(k2,h2) "
          "(Parsegov et al.; Aldana-Lopez et al. 2019), any initial state"};
}

nlohmann::json FixedTimeBacksteppingController::derived_gains() const {
  const auto [a, b] = bound_coefficients();
  const double g = virtual_gains_.gamma;
  // The looser Polyakov (TAC 2012) bound 2/(g a) + 2/(g b), for reference.
  return {{"a", a},
          {"b", b},
          {"T_max", settling_bound()},
          {"T_max_polyakov", 2.0 / (g * a) + 2.0 / (g * b)}};
}

std::vector<std::string> FixedTimeBacksteppingController::signal_names() const {
  std::vector<std::string> names = indexed_names("z", dof_);
  const auto alpha = indexed_names("alpha", dof_);
  names.insert(names.end(), alpha.begin(), alpha.end());
  return names;
}

void FixedTimeBacksteppingController::signals(const ControllerInput& in, VectorRef values) const {
  virtual_error(in);
  values.head(dof_) = z_;
  values.segment(dof_, dof_) = alpha_;
}

}  // namespace ctrlbench

CTRLBENCH_REGISTER_CONTROLLER(ctrlbench::FixedTimeBacksteppingController, "fixed-time",
                              "singularity-free fixed-time backstepping, analytic alpha-dot")
