// APTBC: derived gains against the table of docs/aptbc.md, and compute() against an independent
// transcription of (15), (16), (26), (27), (28).
#include <catch2/catch.hpp>

#include <cmath>

#include "controllers/aptbc.hpp"
#include "core/error.hpp"
#include "plants/two_link_arm.hpp"

using namespace ctrlbench;

namespace {

struct GainRow {
  double kappa, kbar1, k1, b, kbar2, k2, m, c;
};

// docs/aptbc.md, "Values for the paper's parameters" (Ts = 5, b = 1.5, g = 5/13, tau = 2, n = 2),
// computed from the paper's formulas independently of the code.
const GainRow kTable[] = {
    {0.3, 8.1681, 4.6664, 0.7351, 1.1855, 0.5188, 13.4678, 0.6844},
    {0.4, 6.1261, 3.4998, 0.9802, 1.5807, 0.6917, 9.4321, 0.9125},
    {0.6, 4.0841, 2.3332, 1.4703, 2.3710, 1.0376, 5.7094, 1.3687},
    {0.9, 2.7227, 1.5555, 2.2054, 3.5565, 1.5563, 3.4560, 2.0531},
};

// Section 4 of the paper: Ts = 5, b = 1.5, g = 5/13, beta1 = beta2 = 1, kappa = 0.4, tau = 2,
// lambda = 1, varpi = 1e-5, k3 = h3 = 0.5; zero initial estimates; five rules centred at
// -2..2 with sigma 1 on unscaled inputs.
AptbcParameters paper_parameters() {
  AptbcParameters p{};
  p.settling_time = 5.0;
  p.b = 1.5;
  p.gamma = 5.0 / 13.0;
  p.beta1 = 1.0;
  p.beta2 = 1.0;
  p.kappa = 0.4;
  p.tau = 2.0;
  p.lambda = 1.0;
  p.varpi = 1e-5;
  p.k3 = 0.5;
  p.h3 = 0.5;
  p.theta_hat0 = 0.0;
  p.dl_hat0 = 0.0;
  p.fuzzy_centres = (Vector(5) << -2.0, -1.0, 0.0, 1.0, 2.0).finished();
  p.fuzzy_width = 1.0;
  p.fuzzy_input_scale = Eigen::Vector3d::Ones();
  return p;
}

AptbcController configured(const nlohmann::json& overrides) {
  AptbcController c;
  const TwoLinkArm nominal(TwoLinkArmParameters::paper_nominal());
  c.configure(c.schema().resolve(overrides, "params", 2), nominal);
  return c;
}

double sgnpow(double x, double a) {
  return x == 0.0 ? 0.0 : (x > 0 ? 1.0 : -1.0) * std::pow(std::fabs(x), a);
}

// Section 4's nominal model, written out again here so the test does not share code with the
// plant under test.
void nominal_terms(const Eigen::Vector2d& q, const Eigen::Vector2d& dq, Eigen::Matrix2d& m,
                   Eigen::Vector2d& cdq, Eigen::Vector2d& g) {
  const double m1 = 1.5, m2 = 0.5, l1 = 1.0, l2 = 0.8, j1 = 5.0, j2 = 5.0, gr = 9.8;
  const double c2 = std::cos(q[1]), s2 = std::sin(q[1]);
  m << (m1 + m2) * l1 * l1 + m2 * l2 * l2 + 2 * m2 * l1 * l2 * c2 + j1,
      m2 * l2 * l2 + m2 * l1 * l2 * c2, m2 * l2 * l2 + m2 * l1 * l2 * c2, m2 * l2 * l2 + j2;
  Eigen::Matrix2d c;
  c << -m2 * l1 * l2 * s2 * dq[1], -m2 * l1 * l2 * s2 * (dq[0] + dq[1]), m2 * l1 * l2 * s2 * dq[0],
      0;
  cdq = c * dq;
  g << (m1 + m2) * l1 * gr * std::cos(q[0]) + m2 * l2 * gr * std::cos(q[0] + q[1]),
      m2 * l2 * gr * std::cos(q[0] + q[1]);
}

struct Evaluation {
  Eigen::Vector2d u;
  Eigen::Vector2d dstate;
};

Evaluation evaluate(const AptbcController& c, double t, const Eigen::Vector2d& q,
                    const Eigen::Vector2d& dq, const ReferenceSample& ref,
                    const Eigen::Vector2d& state) {
  Vector u(2), ds(2);
  const ControllerInput in{t, q, dq, ref, state};
  ControllerOutput out{u, ds};
  c.compute(in, out);
  return {u, ds};
}

}  // namespace

TEST_CASE("aptbc: the shipped defaults are the paper's Section 4 values", "[aptbc]") {
  const AptbcParameters shipped = AptbcController::default_parameters();
  const AptbcParameters paper = paper_parameters();
  CHECK(shipped.settling_time == paper.settling_time);
  CHECK(shipped.b == paper.b);
  CHECK(shipped.gamma == paper.gamma);
  CHECK(shipped.beta1 == paper.beta1);
  CHECK(shipped.beta2 == paper.beta2);
  CHECK(shipped.kappa == paper.kappa);
  CHECK(shipped.tau == paper.tau);
  CHECK(shipped.lambda == paper.lambda);
  CHECK(shipped.varpi == paper.varpi);
  CHECK(shipped.k3 == paper.k3);
  CHECK(shipped.h3 == paper.h3);
  CHECK(shipped.theta_hat0 == paper.theta_hat0);
  CHECK(shipped.dl_hat0 == paper.dl_hat0);
  REQUIRE(shipped.fuzzy_centres.size() == paper.fuzzy_centres.size());
  CHECK(shipped.fuzzy_centres == paper.fuzzy_centres);
  CHECK(shipped.fuzzy_width == paper.fuzzy_width);
  CHECK(shipped.fuzzy_input_scale == paper.fuzzy_input_scale);
}

TEST_CASE("aptbc: derived gains equal the table of docs/aptbc.md to 4 digits", "[aptbc][gains]") {
  AptbcParameters p = paper_parameters();
  for (const auto& row : kTable) {
    p.kappa = row.kappa;
    const AptbcGains k = derive_aptbc_gains(p, 2);
    INFO("kappa = " << row.kappa);
    CHECK(k.kbar1 == Approx(row.kbar1).margin(5e-5));
    CHECK(k.k1 == Approx(row.k1).margin(5e-5));
    CHECK(k.h1 == Approx(row.k1).margin(5e-5));
    CHECK(k.b_coefficient == Approx(row.b).margin(5e-5));
    CHECK(k.kbar2 == Approx(row.kbar2).margin(5e-5));
    CHECK(k.hbar2 == Approx(row.kbar2).margin(5e-5));
    CHECK(k.k2 == Approx(row.k2).margin(5e-5));
    CHECK(k.h2 == Approx(row.k2).margin(5e-5));
    CHECK(k.m1 == Approx(row.m).margin(5e-5));
    CHECK(k.m2 == Approx(row.m).margin(5e-5));
    CHECK(k.c1 == Approx(row.c).margin(5e-5));
    CHECK(k.c2 == Approx(row.c).margin(5e-5));
    // A * B = (b pi / (g Ts))^2 for every kappa.
    CHECK(k.kbar1 * k.b_coefficient == Approx(std::pow(1.5 * M_PI / (5.0 / 13.0 * 5.0), 2)));
  }
}

TEST_CASE("aptbc: zero error and zero estimates give the nominal feed-forward torque", "[aptbc]") {
  const AptbcController c = configured({{"kappa", 0.4}});
  ReferenceSample ref(2);
  ref.qd << 0.7, -0.3;
  ref.dqd << 0.2, 0.5;
  ref.ddqd << -1.3, 0.8;
  const Eigen::Vector2d q = ref.qd, dq = ref.dqd;
  const Evaluation r = evaluate(c, 0.0, q, dq, ref, Eigen::Vector2d::Zero());
  Eigen::Matrix2d m;
  Eigen::Vector2d cdq, g;
  nominal_terms(q, dq, m, cdq, g);
  const Eigen::Vector2d expected = m * ref.ddqd + cdq + g;
  CHECK((r.u - expected).norm() < 1e-12);
  CHECK(r.dstate.norm() == 0.0);
}

TEST_CASE("aptbc: compute() matches an independent transcription of the law", "[aptbc]") {
  const double kappa = 0.6;
  const AptbcController c = configured({{"kappa", kappa}});
  AptbcParameters p = paper_parameters();
  p.kappa = kappa;
  const AptbcGains k = derive_aptbc_gains(p, 2);
  const double g = 5.0 / 13.0, varpi = 1e-5, tau = 2.0, lambda = 1.0;

  ReferenceSample ref(2);
  ref.qd << 0.4, 1.2;
  ref.dqd << -0.1, 0.3;
  ref.ddqd << 0.6, -0.2;
  const Eigen::Vector2d q(0.55, 0.93), dq(0.4, -0.7);
  const Eigen::Vector2d state(0.8, 0.05);  // theta_hat, dl_hat

  // (15)-(16)
  const Eigen::Vector2d e = q - ref.qd, de = dq - ref.dqd;
  Eigen::Vector2d z;
  for (int i = 0; i < 2; ++i) {
    const double abar = k.k1 * sgnpow(e[i], 1 - g) + k.k2 * sgnpow(e[i], 1 + g) + 0.5 * e[i];
    z[i] = de[i] + abar * std::tanh(e[i] * abar / varpi);
  }
  // Wang-Mendel basis on X = [q; dq; e] with centres -2..2 and sigma 1, by direct products.
  double w[5], total = 0;
  for (int l = 0; l < 5; ++l) {
    const double centre = l - 2.0;
    w[l] = 1.0;
    for (double x : {q[0], q[1], dq[0], dq[1], e[0], e[1]})
      w[l] *= std::exp(-(x - centre) * (x - centre) / 2.0);
    total += w[l];
  }
  double sts = 0;
  for (double wl : w) sts += (wl / total) * (wl / total);
  // (26)
  Eigen::Vector2d v;
  for (int i = 0; i < 2; ++i) {
    v[i] = k.h1 * sgnpow(z[i], 1 - g) + k.h2 * sgnpow(z[i], 1 + g) + 0.5 * z[i] +
           state[0] * sts * z[i] / (2 * tau * tau) + state[1] * z[i] / (2 * tau * tau) -
           ref.ddqd[i];
  }
  Eigen::Matrix2d m;
  Eigen::Vector2d cdq, gv;
  nominal_terms(q, dq, m, cdq, gv);
  const Eigen::Vector2d u_expected = -m * v + cdq + gv;
  // (27), (28)
  const double zz = z.squaredNorm();
  const double dtheta =
      lambda * zz * sts / (2 * tau * tau) - k.m1 * state[0] - k.c1 * std::pow(state[0], 1 + g);
  const double ddl = zz / (2 * tau * tau) - k.m2 * state[1] - k.c2 * std::pow(state[1], 1 + g);

  const Evaluation r = evaluate(c, 1.0, q, dq, ref, state);
  CHECK((r.u - u_expected).norm() < 1e-10 * u_expected.norm());
  CHECK(r.dstate[0] == Approx(dtheta).epsilon(1e-12));
  CHECK(r.dstate[1] == Approx(ddl).epsilon(1e-12));
}

TEST_CASE("aptbc: negative estimates are clamped at 0 before the fractional power", "[aptbc]") {
  const AptbcController c = configured({});
  ReferenceSample ref(2);
  ref.qd << 0.2, 2.0;
  const Eigen::Vector2d q(0.25, 1.9), dq(0.1, 0.1);
  const Evaluation clamped = evaluate(c, 0.0, q, dq, ref, Eigen::Vector2d(-0.3, -0.2));
  const Evaluation zero = evaluate(c, 0.0, q, dq, ref, Eigen::Vector2d::Zero());
  REQUIRE(clamped.u.allFinite());
  REQUIRE(clamped.dstate.allFinite());
  CHECK((clamped.u - zero.u).norm() == 0.0);
  // The linear leakage -m theta_hat still pulls a negative estimate back up.
  CHECK(clamped.dstate[0] > zero.dstate[0]);
  CHECK(clamped.dstate[1] > zero.dstate[1]);
}

TEST_CASE("aptbc: parameters outside the paper's ranges are rejected with the range",
          "[aptbc][errors]") {
  const AptbcController c;
  const auto message_for = [&](const nlohmann::json& params) -> std::string {
    try {
      (void)c.schema().resolve(params, "controller.params", 2);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  };
  CHECK_THAT(message_for({{"gamma", 1.2}}),
             Catch::Contains("controller.params.gamma") && Catch::Contains("0 < gamma < 1"));
  CHECK_THAT(message_for({{"gamma", 0}}), Catch::Contains("0 < gamma < 1"));
  CHECK_THAT(message_for({{"b", 1.0}}), Catch::Contains("b > 1"));
  CHECK_THAT(message_for({{"Ts", 0}}), Catch::Contains("Ts > 0"));
  CHECK_THAT(message_for({{"kappa", -0.4}}), Catch::Contains("kappa > 0"));
  CHECK_THAT(message_for({{"beta1", 0}}), Catch::Contains("beta1 > 0"));
  CHECK_THAT(message_for({{"beta2", -1}}), Catch::Contains("beta2 > 0"));
  CHECK_THAT(message_for({{"tau", 0}}), Catch::Contains("tau > 0"));
  CHECK_THAT(message_for({{"lambda", 0}}), Catch::Contains("lambda > 0"));
  CHECK_THAT(message_for({{"varpi", 0}}), Catch::Contains("varpi > 0"));
  CHECK_THAT(message_for({{"k3", 0.49}}), Catch::Contains("k3 >= 0.5"));
  CHECK_THAT(message_for({{"h3", 0.1}}), Catch::Contains("h3 >= 0.5"));
  CHECK_THAT(message_for({{"kapa", 0.4}}), Catch::Contains("did you mean 'kappa'"));
  CHECK_THAT(message_for({{"kappa", "0.4"}}), Catch::Contains("expected a number"));
  CHECK(message_for({{"kappa", 0.9}, {"Ts", 2.0}}).empty());
}

TEST_CASE("aptbc: declared bound is Ts and the report carries the derived gains", "[aptbc]") {
  const AptbcController c = configured({{"Ts", 3.0}, {"kappa", 0.3}});
  const SettlingBound bound = c.declared_bound();
  CHECK(bound.kind == SettlingBound::Kind::kPredefined);
  REQUIRE(bound.seconds.has_value());
  CHECK(*bound.seconds == 3.0);
  const nlohmann::json gains = c.derived_gains();
  CHECK(gains.at("k1").get<double>() == Approx(c.gains().k1));
  CHECK(gains.at("lemma1_bound_without_residual").get<double>() == Approx(3.0 / 1.5));
}

TEST_CASE("aptbc: clone is independent of the original", "[aptbc]") {
  auto original = std::make_unique<AptbcController>(configured({{"kappa", 0.3}}));
  const auto copy = original->clone();
  ReferenceSample ref(2);
  ref.qd << 0.2, 2.0;
  const Eigen::Vector2d q(1.0, 1.0), dq(0.1, 0.1), state(0.1, 0.2);
  const Evaluation before = evaluate(*original, 0.0, q, dq, ref, state);
  original.reset();  // the clone owns its nominal model and buffers
  const Evaluation after =
      evaluate(static_cast<const AptbcController&>(*copy), 0.0, q, dq, ref, state);
  CHECK((before.u - after.u).norm() == 0.0);
  CHECK((before.dstate - after.dstate).norm() == 0.0);
}
