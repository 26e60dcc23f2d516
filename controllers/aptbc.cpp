#include "controllers/aptbc.hpp"

#include <cmath>
#include <numbers>

#include "core/math/sig.hpp"
#include "core/math/sig_powers.hpp"
#include "core/math/vector_math.hpp"

namespace ctrlbench {

AptbcGains derive_aptbc_gains(const AptbcParameters& p, Eigen::Index dof) {
  constexpr double kPi = std::numbers::pi;
  const double g = p.gamma;
  const double n = static_cast<double>(dof);
  AptbcGains k{};
  k.kbar1 = p.b * kPi / (p.kappa * g * p.settling_time) * std::sqrt(p.beta1 / p.beta2);  // (16)
  k.k1 = k.kbar1 * std::pow(0.5, 1.0 - g / 2.0);
  k.h1 = k.k1;  // (26): h1 = k1
  k.b_coefficient = p.b * kPi * p.kappa / (g * p.settling_time) * std::sqrt(p.beta2 / p.beta1);
  k.kbar2 =
      std::pow(n, g / 2.0) * std::pow(2.0, g / 2.0) * std::pow(3.0, g / 2.0) * k.b_coefficient;
  k.k2 = k.kbar2 * std::pow(0.5, 1.0 + g / 2.0);
  k.hbar2 = k.kbar2;
  k.h2 = k.k2;
  k.m1 = std::pow(k.kbar1, 2.0 / (2.0 - g));  // (28): m1 = m2
  k.m2 = k.m1;
  // (27)-(28) with sqrt(beta1/beta2) as printed (docs/aptbc.md, misprint 5: harmless when
  // beta1 = beta2).
  const double c_common = std::pow(3.0, g / 2.0) * kPi * p.b * p.kappa * (2.0 + g) /
                          (g * p.settling_time * std::pow(2.0, 1.0 + g / 2.0) * (1.0 + g)) *
                          std::sqrt(p.beta1 / p.beta2);
  k.c1 = c_common / std::pow(p.lambda, g / 2.0);
  k.c2 = c_common;
  k.k3 = p.k3;
  k.h3 = p.h3;
  return k;
}

std::string AptbcController::name() const {
  switch (variant_) {
    case AptbcVariant::kPaper:
      return "aptbc";
    case AptbcVariant::kWithoutFuzzy:
      return "aptbc-nofuzzy";
    case AptbcVariant::kAlphaDotFeedForward:
      return "aptbc-ff";
  }
  return "aptbc";
}

const ParameterBinding<AptbcParameters>& AptbcController::parameters() {
  using P = AptbcParameters;
  static const auto kParameters =
      ParameterBinding<P>()
          .number("Ts", &P::settling_time, 5.0, Range::greater_than(0.0), "s",
                  "predefined settling time (3)")
          .number("b", &P::b, 1.5, Range::greater_than(1.0), "", "conservatism factor of Lemma 1")
          .number("gamma", &P::gamma, 5.0 / 13.0, Range::open(0.0, 1.0), "", "power exponent")
          .number("beta1", &P::beta1, 1.0, Range::greater_than(0.0), "",
                  "weight of V^(1-g/2) in (3)")
          .number("beta2", &P::beta2, 1.0, Range::greater_than(0.0), "",
                  "weight of V^(1+g/2) in (3)")
          .number("kappa", &P::kappa, 0.4, Range::greater_than(0.0), "",
                  "tuning parameter: smaller is more accurate and needs more torque")
          .number("tau", &P::tau, 2.0, Range::greater_than(0.0), "",
                  "Young's-inequality constant, (29)-(30)")
          .number("lambda", &P::lambda, 1.0, Range::greater_than(0.0), "",
                  "fuzzy adaptation gain (27)")
          .number("varpi", &P::varpi, 1e-5, Range::greater_than(0.0), "", "tanh width of (15)")
          .number("k3", &P::k3, 0.5, Range::at_least(0.5), "",
                  "linear gain of the virtual control (16)")
          .number("h3", &P::h3, 0.5, Range::at_least(0.5), "", "linear gain of the control (26)")
          .number("theta_hat0", &P::theta_hat0, 0.0, Range::at_least(0.0), "",
                  "initial fuzzy-weight estimate")
          .number("dl_hat0", &P::dl_hat0, 0.0, Range::at_least(0.0), "",
                  "initial disturbance-bound estimate")
          .number_list("fuzzy_centres", &P::fuzzy_centres, {-2.0, -1.0, 0.0, 1.0, 2.0},
                       Range::any(), 0, "",
                       "centre of each fuzzy rule, the same on every input; count = rule count")
          .number("fuzzy_width", &P::fuzzy_width, 1.0, Range::greater_than(0.0), "",
                  "sigma of the Gaussian memberships")
          .number_list("fuzzy_input_scale", &P::fuzzy_input_scale, {1.0, 1.0, 1.0},
                       Range::at_least(0.0), 3, "",
                       "factors applied to the q, dq and e inputs of the fuzzy system");
  return kParameters;
}

const ParameterSchema& AptbcController::schema() const { return parameters().schema(); }

AptbcParameters AptbcController::default_parameters() {
  // No parameter is per joint: the defaults do not depend on the arm.
  return parameters().values(parameters().schema().resolve(nullptr, "", 0));
}

void AptbcController::configure(const nlohmann::json& params, const RigidBodyModel& nominal) {
  parameters().assign(params, params_);
  fuzzy_.configure(params_.fuzzy_centres, params_.fuzzy_width, params_.fuzzy_input_scale,
                   3 * nominal.dof());

  const Eigen::Index n = nominal.dof();
  gains_ = derive_aptbc_gains(params_, n);
  virtual_gains_ = {gains_.k1, gains_.k2, gains_.k3, params_.gamma, params_.varpi};
  nominal_.configure(nominal);
  dof_ = n;
  inverse_two_tau2_ = 1.0 / (2.0 * params_.tau * params_.tau);
  inverse_varpi_ = 1.0 / params_.varpi;
  for (auto* v : {&ws_.e, &ws_.de, &ws_.alpha, &ws_.alpha_dot, &ws_.z, &ws_.acceleration,
                  &ws_.e_low, &ws_.e_high, &ws_.z_low, &ws_.z_high, &ws_.abar}) {
    *v = Vector::Zero(n);
  }
}

void AptbcController::initial_state(VectorRef state) const {
  state << params_.theta_hat0, params_.dl_hat0;
}

template <int N>
void AptbcController::virtual_error(const ControllerInput& in, Workspace<N>& w) const {
  using Map = Eigen::Map<const Eigen::Matrix<double, N, 1>>;
  const Eigen::Index n = N == Eigen::Dynamic ? dof_ : N;  // a constant the compiler unrolls
  w.e = Map(in.q.data(), n) - Map(in.reference.qd.data(), n);
  w.de = Map(in.dq.data(), n) - Map(in.reference.dqd.data(), n);
  // The powers of (16) for all joints at once (one two-lane log and exp per two joints).
  sig_pairs(w.e.data(), n, params_.gamma, w.e_low.data(), w.e_high.data());
  if (variant_ == AptbcVariant::kAlphaDotFeedForward) {
    for (Eigen::Index i = 0; i < n; ++i) {
      const VirtualControl vc =
          virtual_control_with_rate(w.e[i], w.de[i], {w.e_low[i], w.e_high[i]}, virtual_gains_);
      w.alpha[i] = vc.alpha;
      w.alpha_dot[i] = vc.alpha_dot;
    }
  } else {
    // (15): alpha = -abar tanh(e abar / varpi), the tanh two joints per call.
    for (Eigen::Index i = 0; i < n; ++i) {
      w.abar[i] = alpha_bar(w.e[i], {w.e_low[i], w.e_high[i]}, virtual_gains_);
      w.alpha[i] = w.e[i] * w.abar[i] * inverse_varpi_;
    }
    vector_math::tanh_each(w.alpha.data(), w.alpha.data(), n);
    for (Eigen::Index i = 0; i < n; ++i) w.alpha[i] *= -w.abar[i];
  }
  w.z = w.de - w.alpha;
}

template <int N>
void AptbcController::evaluate(const ControllerInput& in, ControllerOutput& out,
                               Workspace<N>& w) const {
  using Map = Eigen::Map<const Eigen::Matrix<double, N, 1>>;
  const Eigen::Index n = N == Eigen::Dynamic ? dof_ : N;  // a constant the compiler unrolls
  const double g = params_.gamma;
  // The estimate powers and the fuzzy basis depend on the input alone: formed first, their
  // transcendental calls overlap the dependent chain of the virtual control (log, exp, tanh, then
  // log and exp of z) instead of waiting behind it. The values are the same in any order.
  const double theta_hat = std::max(in.state[0], 0.0);
  const double dl_hat = std::max(in.state[1], 0.0);
  // theta_hat^(1+g) and dl_hat^(1+g) of (27)-(28), one two-lane log and exp.
  double estimate_powers[2] = {theta_hat, dl_hat};
  non_negative_powers(estimate_powers, 2, 1.0 + g, estimate_powers);
  virtual_error(in, w);
  // S^T S of (24), from B = s_q sum(q) + s_dq sum(dq) + s_e sum(e) (controllers/fuzzy_basis.hpp).
  const Eigen::Vector3d& scale = fuzzy_.input_scale();
  const double basis_norm2 =
      fuzzy_.squared_norm(scale[0] * Map(in.q.data(), n).sum() +
                              scale[1] * Map(in.dq.data(), n).sum() + scale[2] * w.e.sum(),
                          3 * n);
  const double fuzzy_weight = variant_ == AptbcVariant::kWithoutFuzzy ? 0.0 : 1.0;
  const double adaptive_gain =
      (fuzzy_weight * theta_hat * basis_norm2 + dl_hat) * inverse_two_tau2_;

  // (26): u = M0 a + C0 dq + G0 with a = -(h1 sig^(1-g)(z) + h2 sig^(1+g)(z) + h3 z
  //        + (theta_hat eta + dl_hat) z / (2 tau^2) - ddqd)  [-M0 F expanded as C0 dq + G0].
  const Map ddqd(in.reference.ddqd.data(), n);
  sig_pairs(w.z.data(), n, g, w.z_low.data(), w.z_high.data());
  for (Eigen::Index i = 0; i < n; ++i) {
    w.acceleration[i] = ddqd[i] - gains_.h1 * w.z_low[i] - gains_.h2 * w.z_high[i] -
                        (gains_.h3 + adaptive_gain) * w.z[i];
  }
  if (variant_ == AptbcVariant::kAlphaDotFeedForward) w.acceleration += w.alpha_dot;
  nominal_.inverse_dynamics(in.q, in.dq, w.acceleration, out.torque);

  const double z_norm2 = w.z.squaredNorm();
  out.state_derivative[0] =
      fuzzy_weight * params_.lambda * basis_norm2 * z_norm2 * inverse_two_tau2_ -
      gains_.m1 * in.state[0] - gains_.c1 * estimate_powers[0];  // (27)
  out.state_derivative[1] = z_norm2 * inverse_two_tau2_ - gains_.m2 * in.state[1] -
                            gains_.c2 * estimate_powers[1];  // (28)
}

void AptbcController::compute(const ControllerInput& in, ControllerOutput& out) const {
  if (dof_ == 2) {
    Workspace<2> w;
    evaluate(in, out, w);
  } else {
    evaluate(in, out, ws_);
  }
}

SettlingBound AptbcController::declared_bound() const {
  return {SettlingBound::Kind::kPredefined, params_.settling_time,
          "Theorem 1 / Lemma 1 of the paper: e enters a residual set within Ts (practical "
          "predefined-time stability), whatever the initial state"};
}

nlohmann::json AptbcController::derived_gains() const {
  return {{"kbar1", gains_.kbar1},
          {"k1", gains_.k1},
          {"h1", gains_.h1},
          {"B", gains_.b_coefficient},
          {"kbar2", gains_.kbar2},
          {"k2", gains_.k2},
          {"hbar2", gains_.hbar2},
          {"h2", gains_.h2},
          {"m1", gains_.m1},
          {"m2", gains_.m2},
          {"c1", gains_.c1},
          {"c2", gains_.c2},
          {"k3", gains_.k3},
          {"h3", gains_.h3},
          {"fuzzy_rules", fuzzy_.rule_count()},
          {"lemma1_bound_without_residual", params_.settling_time / params_.b}};
}

std::vector<std::string> AptbcController::signal_names() const {
  std::vector<std::string> names = indexed_names("z", dof_);
  const auto alpha = indexed_names("alpha", dof_);
  names.insert(names.end(), alpha.begin(), alpha.end());
  return names;  // theta_hat and dl_hat are states: the log holds them already
}

void AptbcController::signals(const ControllerInput& in, VectorRef values) const {
  virtual_error(in, ws_);
  values.head(dof_) = ws_.z;
  values.segment(dof_, dof_) = ws_.alpha;
}

}  // namespace ctrlbench

CTRLBENCH_REGISTER_CONTROLLER(ctrlbench::AptbcController, "aptbc",
                              "adaptive tunable predefined-time backstepping with a fuzzy "
                              "approximator (the paper's law, (15)-(16), (26)-(28))")
