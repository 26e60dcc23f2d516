#include "controllers/predefined_time_smc.hpp"

#include <cmath>
#include <numbers>

#include "core/math/sig.hpp"

namespace ctrlbench {

const ParameterBinding<PredefinedTimeSmcController>& PredefinedTimeSmcController::parameters() {
  using Self = PredefinedTimeSmcController;
  static const auto kParameters =
      ParameterBinding<Self>()
          .number("Tc1", &Self::tc1_, 1.5, Range::greater_than(0.0), "s",
                  "predefined time of the sliding phase")
          .number("Tc2", &Self::tc2_, 1.5, Range::greater_than(0.0), "s",
                  "predefined time of the reaching phase")
          .number("gamma", &Self::gamma_, 0.5, Range::open(0.0, 1.0), "", "power exponent")
          .number("eps", &Self::eps_, 1e-3, Range::greater_than(0.0), "rad",
                  "half-width of the C1 patch of f")
          .number("k", &Self::k_, 1.0, Range::at_least(0.0), "rad/s^2",
                  "robust gain K on tanh(s/phi)")
          .number("phi", &Self::phi_, 0.02, Range::greater_than(0.0), "rad/s",
                  "width of tanh(s/phi)");
  return kParameters;
}

const ParameterSchema& PredefinedTimeSmcController::schema() const { return parameters().schema(); }

void PredefinedTimeSmcController::configure(const nlohmann::json& params,
                                            const RigidBodyModel& nominal) {
  parameters().assign(params, *this);
  c1_ = std::numbers::pi / (2.0 * gamma_ * tc1_);
  c2_ = std::numbers::pi / (2.0 * gamma_ * tc2_);
  eps_power_ = std::pow(eps_, -gamma_);
  eps_power_over_eps_ = std::pow(eps_, -1.0 - gamma_);
  inverse_phi_ = 1.0 / phi_;
  nominal_.configure(nominal);
  for (Vector* v : {&e_, &de_, &s_, &acceleration_, &e_low_, &e_high_}) {
    *v = Vector::Zero(nominal.dof());
  }
}

double PredefinedTimeSmcController::surface(double e, const SigPair& powers) const {
  const double abs_e = std::abs(e);
  const double f = abs_e >= eps_
                       ? powers.low
                       : (1.0 + gamma_) * eps_power_ * e - gamma_ * eps_power_over_eps_ * e * abs_e;
  return c1_ * (f + powers.high);
}

double PredefinedTimeSmcController::surface_slope(double e, const SigPair& powers) const {
  // |e|^-g = |e|^(1-g) / |e| and |e|^g = |e|^(1+g) / |e|, from the powers already formed.
  const double abs_e = std::abs(e);
  const double df = abs_e >= eps_
                        ? (1.0 - gamma_) * std::abs(powers.low) / abs_e
                        : (1.0 + gamma_) * eps_power_ - 2.0 * gamma_ * eps_power_over_eps_ * abs_e;
  const double abs_e_to_g = abs_e > 0.0 ? std::abs(powers.high) / abs_e : 0.0;
  return c1_ * (df + (1.0 + gamma_) * abs_e_to_g);
}

void PredefinedTimeSmcController::sliding_variable(const ControllerInput& in) const {
  e_ = in.q - in.reference.qd;
  de_ = in.dq - in.reference.dqd;
  for (Eigen::Index i = 0; i < e_.size(); ++i) {
    const SigPair powers = sig_pair(e_[i], gamma_);  // kept for Phi'(e) in compute()
    e_low_[i] = powers.low;
    e_high_[i] = powers.high;
    s_[i] = de_[i] + surface(e_[i], powers);
  }
}

void PredefinedTimeSmcController::compute(const ControllerInput& in, ControllerOutput& out) const {
  sliding_variable(in);
  for (Eigen::Index i = 0; i < e_.size(); ++i) {
    const double s = s_[i];
    const SigPair s_powers = sig_pair(s, gamma_);
    acceleration_[i] = in.reference.ddqd[i] -
                       surface_slope(e_[i], {e_low_[i], e_high_[i]}) * de_[i] -
                       c2_ * (s_powers.low + s_powers.high) - k_ * std::tanh(s * inverse_phi_);
  }
  nominal_.inverse_dynamics(in.q, in.dq, acceleration_, out.torque);
}

SettlingBound PredefinedTimeSmcController::declared_bound() const {
  return {SettlingBound::Kind::kPredefined, tc1_ + tc2_,
          "Tc1 + Tc2: s reaches 0 within Tc2, then e reaches the eps patch within Tc1 "
          "(Sanchez-Torres et al. 2018), any initial state, when K >= |rho|"};
}

nlohmann::json PredefinedTimeSmcController::derived_gains() const {
  return {{"c1", c1_}, {"c2", c2_}, {"bound", tc1_ + tc2_}};
}

std::vector<std::string> PredefinedTimeSmcController::signal_names() const {
  return indexed_names("s", s_.size());
}

void PredefinedTimeSmcController::signals(const ControllerInput& in, VectorRef values) const {
  sliding_variable(in);
  values = s_;
}

}  // namespace ctrlbench

CTRLBENCH_REGISTER_CONTROLLER(ctrlbench::PredefinedTimeSmcController, "pt-smc",
                              "two-stage predefined-time sliding mode with the C1 patch")
