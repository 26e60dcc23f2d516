// Adaptive tunable predefined-time backstepping control (APTBC) with a fuzzy approximator:
// H. Shi, S. Xie, Q. Chen, S. Hu, S. Yi, "Adaptive Tunable Predefined-Time Backstepping Control
// for Uncertain Robotic Manipulators". docs/aptbc.md gives the law as implemented, its gains, the
// paper's misprints and how they are read, and the choices the paper leaves open.
//
//   e = q - qd,  de = dq - dqd,  sig^a(x) = |x|^a sign(x)
//   (16) abar_i = k1 sig^(1-g)(e_i) + k2 sig^(1+g)(e_i) + k3 e_i
//   (15) alpha_i = -abar_i tanh(e_i abar_i / varpi),   z = de - alpha
//   (26) u = -M0 ( h1 sig^(1-g)(z) + h2 sig^(1+g)(z) + h3 z
//                 + (theta_hat eta + dl_hat I) z / (2 tau^2) - ddqd ) + C0 dq + G0
//        eta = diag(S_i^T S_i)
//   (27) d theta_hat/dt = lambda sum_{i=1..n} z_i^2 S_i^T S_i / (2 tau^2) - m1 theta_hat
//                         - c1 theta_hat^(1+g)
//   (28) d dl_hat/dt    = ||z||^2 / (2 tau^2) - m2 dl_hat - c2 dl_hat^(1+g)
// alpha-dot is not fed forward: it is part of the lumped uncertainty the fuzzy system stands for
// (Lambda = Upsilon - alpha-dot, (23)). Estimates are clamped at 0 before the fractional power
// (Lemma 4 needs non-negative estimates; docs/aptbc.md, misprint 10). Theorem 1: e reaches a
// residual set within the predefined time Ts.
#pragma once

#include <memory>

#include "controllers/fuzzy_basis.hpp"
#include "controllers/nominal_dynamics.hpp"
#include "controllers/virtual_control.hpp"
#include "core/control/controller_base.hpp"
#include "core/params/parameter_binding.hpp"

namespace ctrlbench {

/// \brief The controller's parameters: the design parameters of the paper (Section 3), the
/// initial estimates and the fuzzy system. Their defaults (Section 4's values) are declared once,
/// in the controller's parameter binding: take them from AptbcController::default_parameters().
struct AptbcParameters {
  double settling_time;  ///< Ts, the predefined time
  double b;
  double gamma;
  double beta1;
  double beta2;
  double kappa;
  double tau;
  double lambda;
  double varpi;
  double k3;
  double h3;
  double theta_hat0;  ///< initial fuzzy-weight estimate
  double dl_hat0;     ///< initial disturbance-bound estimate
  Vector fuzzy_centres;
  double fuzzy_width;
  Eigen::Vector3d fuzzy_input_scale;  ///< factors on the q, dq and e inputs
};

/// \brief Gains derived from AptbcParameters (docs/aptbc.md, Gains). A multiplies V^(1-g/2) and
/// B multiplies V^(1+g/2) in (3).
struct AptbcGains {
  double kbar1, k1,
      h1;  ///< kbar1 = A = b pi/(kappa g Ts) sqrt(beta1/beta2); k1 = h1 = kbar1 2^-(1-g/2)
  double b_coefficient;  ///< B = b pi kappa/(g Ts) sqrt(beta2/beta1)
  double kbar2, k2;      ///< kbar2 = n^(g/2) 2^(g/2) 3^(g/2) B; k2 = kbar2 2^-(1+g/2)
  double hbar2, h2;      ///< equal to kbar2, k2
  double m1, m2;         ///< A^(2/(2-g))
  double c1, c2;         ///< (27), (28); c2 is c1 without lambda^(g/2)
  double k3, h3;
};

AptbcGains derive_aptbc_gains(const AptbcParameters& p, Eigen::Index dof);

/// The paper's law, and two variants for comparison (controllers/aptbc_variants.cpp).
enum class AptbcVariant {
  kPaper,                ///< "aptbc": (26) as printed
  kWithoutFuzzy,         ///< "aptbc-nofuzzy": the theta_hat eta z term off (ablation)
  kAlphaDotFeedForward,  ///< "aptbc-ff": + M0 alpha-dot in (26), alpha-dot analytic, (17)-(18)
};

class AptbcController final : public CopyableController<AptbcController> {
 public:
  explicit AptbcController(AptbcVariant variant = AptbcVariant::kPaper) : variant_(variant) {}

  std::string name() const override;
  const ParameterSchema& schema() const override;
  void configure(const nlohmann::json& params, const RigidBodyModel& nominal) override;
  Eigen::Index state_size() const override { return 2; }
  void initial_state(VectorRef state) const override;
  void compute(const ControllerInput& in, ControllerOutput& out) const override;
  SettlingBound declared_bound() const override;
  nlohmann::json derived_gains() const override;
  std::vector<std::string> signal_names() const override;
  void signals(const ControllerInput& in, VectorRef values) const override;
  std::vector<std::string> state_names() const override { return {"theta_hat", "dl_hat"}; }

  const AptbcGains& gains() const { return gains_; }

  /// The shipped defaults, resolved through the schema.
  static AptbcParameters default_parameters();

 private:
  static const ParameterBinding<AptbcParameters>& parameters();

  // Scratch of one evaluation. The two-joint arm of the paper gets fixed-size types on the stack
  // (chosen once per call by the configured DOF, a branch that is always predicted), any other
  // DOF the dynamic-size member ws_, sized in configure(). compute() writes only there and to its
  // outputs.
  template <int N>
  struct Workspace {
    Eigen::Matrix<double, N, 1> e, de, alpha, alpha_dot, z, acceleration;
    Eigen::Matrix<double, N, 1> e_low, e_high, z_low, z_high;  ///< sig^(1-g), sig^(1+g) of e, z
    Eigen::Matrix<double, N, 1> abar;                          ///< (16)
  };

  /// Virtual control (15)-(16) and virtual error z for the current input, into w.
  template <int N>
  void virtual_error(const ControllerInput& in, Workspace<N>& w) const;
  template <int N>
  void evaluate(const ControllerInput& in, ControllerOutput& out, Workspace<N>& w) const;

  AptbcVariant variant_;
  AptbcParameters params_{};
  AptbcGains gains_{};
  VirtualControlGains virtual_gains_{};
  FuzzyBasis fuzzy_;
  NominalDynamics nominal_;
  Eigen::Index dof_ = 0;
  double inverse_two_tau2_ = 0.0;  ///< 1 / (2 tau^2) of (26)-(28)
  double inverse_varpi_ = 0.0;     ///< 1 / varpi of (15)
  mutable Workspace<Eigen::Dynamic> ws_;
};

}  // namespace ctrlbench
