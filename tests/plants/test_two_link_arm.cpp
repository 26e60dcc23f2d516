// Properties of the paper's two-link arm that hold for any correct rigid-body model.
#include <catch2/catch.hpp>

#include <cstring>
#include <random>

#include <Eigen/Eigenvalues>

#include "core/model/plant.hpp"
#include "core/scenario/disturbance.hpp"
#include "core/scenario/reference_trajectory.hpp"
#include "core/sim/simulator.hpp"
#include "plants/two_link_arm.hpp"
#include "support/free_response.hpp"
#include "support/model_terms.hpp"

using namespace ctrlbench;

namespace {}  // namespace

TEST_CASE("two-link arm: M(q) is symmetric positive definite at random states", "[plant]") {
  const TwoLinkArm arm(TwoLinkArmParameters::paper_true());
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(-10.0, 10.0);
  for (int k = 0; k < 200; ++k) {
    const Vector q = Eigen::Vector2d(angle(rng), angle(rng));
    const Matrix m = test::mass_matrix_at(arm, q);
    REQUIRE((m - m.transpose()).norm() == 0.0);
    const Eigen::SelfAdjointEigenSolver<Matrix> eig(m);
    REQUIRE(eig.eigenvalues().minCoeff() > 0.0);
  }
}

TEST_CASE("two-link arm: dM/dt - 2C is skew-symmetric", "[plant]") {
  // dM/dt = sum_j dM/dq_j dq_j by central differences; the identity is exact for the Christoffel
  // form of C, so the residual is only the finite-difference error.
  const TwoLinkArm arm(TwoLinkArmParameters::paper_nominal());
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> value(-3.0, 3.0);
  const double h = 1e-6;
  for (int k = 0; k < 100; ++k) {
    const Vector q = Eigen::Vector2d(value(rng), value(rng));
    const Vector dq = Eigen::Vector2d(value(rng), value(rng));
    const Matrix dm =
        (test::mass_matrix_at(arm, q + h * dq) - test::mass_matrix_at(arm, q - h * dq)) / (2.0 * h);
    Matrix c(2, 2);
    arm.coriolis_matrix(q, dq, c);
    const Matrix n = dm - 2.0 * c;
    REQUIRE((n + n.transpose()).cwiseAbs().maxCoeff() < 1e-8);
    // And x^T N x = 0 for any x.
    const Vector x = Eigen::Vector2d(value(rng), value(rng));
    REQUIRE(std::abs(x.dot(n * x)) < 1e-8);
  }
}

TEST_CASE("two-link arm: G is the gradient of the potential energy", "[plant]") {
  const TwoLinkArm arm(TwoLinkArmParameters::paper_true());
  const Vector q = Eigen::Vector2d(0.3, -1.1);
  Vector g(2);
  arm.gravity(q, g);
  const double h = 1e-6;
  for (int i = 0; i < 2; ++i) {
    Vector qp = q, qm = q;
    qp[i] += h;
    qm[i] -= h;
    const double dp = (arm.potential_energy(qp) - arm.potential_energy(qm)) / (2.0 * h);
    REQUIRE(dp == Approx(g[i]).epsilon(1e-8));
  }
}

TEST_CASE("two-link arm: the paper's entries at a hand-computed state", "[plant]") {
  // q = [0, pi/2]: cos q2 = 0, sin q2 = 1; true masses 1.2, 0.4; l1 = 1, l2 = 0.8, J = 5.
  const TwoLinkArm arm(TwoLinkArmParameters::paper_true());
  const Vector q = Eigen::Vector2d(0.0, M_PI / 2.0);
  const Vector dq = Eigen::Vector2d(0.5, -0.25);
  const Matrix m = test::mass_matrix_at(arm, q);
  CHECK(m(0, 0) == Approx(1.6 * 1.0 + 0.4 * 0.64 + 5.0));
  CHECK(m(0, 1) == Approx(0.4 * 0.64).margin(1e-15));
  CHECK(m(1, 1) == Approx(0.4 * 0.64 + 5.0));
  Matrix c(2, 2);
  arm.coriolis_matrix(q, dq, c);
  const double h = 0.4 * 1.0 * 0.8;
  CHECK(c(0, 0) == Approx(-h * -0.25));
  CHECK(c(0, 1) == Approx(-h * 0.25));
  CHECK(c(1, 0) == Approx(h * 0.5));
  CHECK(c(1, 1) == 0.0);
  Vector g(2);
  arm.gravity(q, g);
  CHECK(g[0] == Approx(1.6 * 9.8 + 0.4 * 0.8 * 9.8 * std::cos(M_PI / 2.0)));
  CHECK(g[1] == Approx(0.4 * 0.8 * 9.8 * std::cos(M_PI / 2.0)).margin(1e-15));
}

TEST_CASE("two-link arm: RK4 at dt = 1e-4 conserves energy over 10 s with u = d = 0",
          "[plant][sim]") {
  const Plant plant(std::make_unique<TwoLinkArm>(TwoLinkArmParameters::paper_true()));
  // A fast swing through gravity: energy moves between kinetic and potential.
  const auto energy = test::free_response_energy(plant, {1.0, -0.5, 2.0, -1.0}, 10.0);
  double worst = 0.0;
  for (double e : energy)
    worst = std::max(worst, std::abs(e - energy.front()) / std::abs(energy.front()));
  INFO("worst relative energy drift " << worst);
  REQUIRE(worst < 1e-8);
  const Eigen::Vector2d q0(1.0, -0.5), dq0(2.0, -1.0);
  const double kinetic0 = plant.total_energy(q0, dq0) - plant.model().potential_energy(q0);
  CHECK(kinetic0 > 1.0);  // the arm really moves
}

TEST_CASE("two-link arm: a model gives the same bits whatever model evaluated the angles before",
          "[plant]") {
  // The nominal and the true arm share the sines and cosines of the angles evaluated last on a
  // thread (plants/two_link_arm.cpp). Whatever order the two models and the states come in,
  // each result equals a fresh evaluation of that model alone, bit for bit, and the closed form
  // with std::sin and std::cos to 1e-13.
  const TwoLinkArm truth(TwoLinkArmParameters::paper_true());
  const TwoLinkArm nominal(TwoLinkArmParameters::paper_nominal());
  const Vector tau = Eigen::Vector2d(3.0, -1.5);
  const std::vector<Vector> states = {Eigen::Vector2d(0.3, -1.1), Eigen::Vector2d(-0.0, 0.0),
                                      Eigen::Vector2d(0.0, -0.0), Eigen::Vector2d(2.0, 4.5),
                                      Eigen::Vector2d(0.3, -1.1)};
  const Vector dq = Eigen::Vector2d(0.4, -0.2);
  const auto ddq_of = [&](const TwoLinkArm& arm, const Vector& q) {
    Vector ddq(2);
    arm.forward_dynamics(q, dq, tau, ddq);
    return ddq;
  };
  // Alone: each state evaluated on a model after an unrelated state.
  const Vector unrelated = Eigen::Vector2d(-2.7, 0.9);
  std::vector<Vector> alone_truth, alone_nominal;
  for (const auto& q : states) {
    ddq_of(nominal, unrelated);
    alone_truth.push_back(ddq_of(truth, q));
    ddq_of(truth, unrelated);
    alone_nominal.push_back(ddq_of(nominal, q));
  }
  for (std::size_t k = 0; k < states.size(); ++k) {
    const Vector& q = states[k];
    INFO("state " << k);
    // Interleaved: the other model evaluated the same angles just before.
    const Vector n = ddq_of(nominal, q);
    const Vector t = ddq_of(truth, q);
    CHECK(std::memcmp(t.data(), alone_truth[k].data(), 2 * sizeof(double)) == 0);
    CHECK(std::memcmp(n.data(), alone_nominal[k].data(), 2 * sizeof(double)) == 0);
    // The closed form of the header, with the true masses.
    const TwoLinkArmParameters p = TwoLinkArmParameters::paper_true();
    const double c2 = std::cos(q[1]), s2 = std::sin(q[1]);
    const double m11 =
        (p.m1 + p.m2) * p.l1 * p.l1 + p.m2 * p.l2 * p.l2 + 2.0 * p.m2 * p.l1 * p.l2 * c2 + p.j1;
    const double m12 = p.m2 * p.l2 * p.l2 + p.m2 * p.l1 * p.l2 * c2;
    const double m22 = p.m2 * p.l2 * p.l2 + p.j2;
    const double h = p.m2 * p.l1 * p.l2 * s2;
    const double g12 = p.m2 * p.l2 * p.g * std::cos(q[0] + q[1]);
    const double b1 = -h * dq[1] * dq[0] - h * (dq[0] + dq[1]) * dq[1] +
                      (p.m1 + p.m2) * p.l1 * p.g * std::cos(q[0]) + g12;
    const double b2 = h * dq[0] * dq[0] + g12;
    const double det = m11 * m22 - m12 * m12;
    CHECK(t[0] == Approx((m22 * (tau[0] - b1) - m12 * (tau[1] - b2)) / det).epsilon(1e-13));
    CHECK(t[1] == Approx((m11 * (tau[1] - b2) - m12 * (tau[0] - b1)) / det).epsilon(1e-13));
  }
}
