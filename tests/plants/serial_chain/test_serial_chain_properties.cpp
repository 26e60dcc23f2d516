// The recursive dynamics (plants/serial_chain) against the analytic two-link arm, against the
// laws of mechanics they must obey (M symmetric positive definite, dM/dt - 2C skew-symmetric, the
// energy of a free-swinging arm conserved), on chains longer than the fixed-size workspaces
// (against KDL), and without allocating.
#include <catch2/catch.hpp>

#include <cmath>
#include <memory>
#include <random>

#include <fmt/format.h>
#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <kdl/chain.hpp>
#include <kdl/frames.hpp>
#include <kdl/segment.hpp>

#include "core/diagnostics/allocation_counter.hpp"
#include "core/model/plant.hpp"
#include "plants/kdl_chain_model.hpp"
#include "plants/serial_chain/serial_chain.hpp"
#include "plants/serial_chain/serial_chain_model.hpp"
#include "plants/two_link_arm.hpp"
#include "support/model_terms.hpp"
#include "support/shipped_arms.hpp"
#include "support/test_paths.hpp"

using namespace ctrlbench;

namespace {

/// The paper's arm from its URDF, as a suite builds it (armature 5 kg m^2, gravity -9.8 y).
std::unique_ptr<RigidBodyModel> paper_arm_by_recursion(double mass_scale) {
  test::ShippedArm arm;
  arm.urdf = test::source_path("plants/models/two_link_arm.urdf").string();
  arm.urdf_params = {{"armature", {5}}, {"gravity", {0, -9.8, 0}}, {"mass_scale", {mass_scale}}};
  return test::urdf_model(arm);
}

/// A chain of `joints` revolute joints with tilted axes, offsets, a fixed segment after every
/// third joint, and link inertias off their frames' axes: nothing aligned by construction.
KDL::Chain long_chain(int joints) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  KDL::Chain chain;
  const auto inertia = [&] {
    const KDL::Vector com(0.1 * u(rng), 0.1 * u(rng), 0.2 + 0.05 * u(rng));
    return KDL::RigidBodyInertia(
        1.0 + 0.5 * u(rng), com,
        KDL::RotationalInertia(0.02, 0.03, 0.025, 0.002 * u(rng), 0.002 * u(rng), 0.002 * u(rng)));
  };
  for (int j = 0; j < joints; ++j) {
    const KDL::Frame origin(KDL::Rotation::RPY(0.4 * u(rng), 0.4 * u(rng), 0.4 * u(rng)),
                            KDL::Vector(0.05 * u(rng), 0.05 * u(rng), 0.3));
    KDL::Vector axis(0.3 * u(rng), 0.3 * u(rng), 1.0);
    axis.Normalize();
    chain.addSegment(KDL::Segment(
        KDL::Joint(fmt::format("j{}", j), origin.p, origin.M * axis, KDL::Joint::RotAxis), origin,
        inertia()));
    if (j % 3 == 2) {
      chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::None),
                                    KDL::Frame(KDL::Rotation::RotX(0.3), KDL::Vector(0, 0.05, 0.1)),
                                    inertia()));
    }
  }
  return chain;
}

}  // namespace

TEST_CASE("serial chain: the paper's arm from its URDF equals the closed form to 1e-12",
          "[serial_chain][two_link]") {
  for (const double scale : {1.0, 0.8}) {
    INFO("mass scale " << scale);
    const auto recursive = paper_arm_by_recursion(scale);
    const TwoLinkArm analytic(scale == 1.0 ? TwoLinkArmParameters::paper_nominal()
                                           : TwoLinkArmParameters::paper_true());
    std::mt19937 rng(3);
    for (int k = 0; k < 100; ++k) {
      const Vector q = test::uniform_vector(rng, 2, 4.0), dq = test::uniform_vector(rng, 2, 4.0),
                   v = test::uniform_vector(rng, 2, 4.0), a = test::uniform_vector(rng, 2, 4.0),
                   tau = test::uniform_vector(rng, 2, 40.0);
      const Matrix m = test::mass_matrix_at(analytic, q);
      const double scale_m = m.cwiseAbs().maxCoeff();
      CHECK((test::mass_matrix_at(*recursive, q) - m).cwiseAbs().maxCoeff() < 1e-12 * scale_m);
      Vector expected(2), got(2);
      analytic.coriolis_product(q, dq, v, expected);
      recursive->coriolis_product(q, dq, v, got);
      CHECK((got - expected).cwiseAbs().maxCoeff() <
            1e-12 * (1.0 + expected.cwiseAbs().maxCoeff()));
      analytic.gravity(q, expected);
      recursive->gravity(q, got);
      CHECK((got - expected).cwiseAbs().maxCoeff() <
            1e-12 * (1.0 + expected.cwiseAbs().maxCoeff()));
      REQUIRE(analytic.inverse_dynamics(q, dq, a, expected).ok());
      REQUIRE(recursive->inverse_dynamics(q, dq, a, got).ok());
      CHECK((got - expected).cwiseAbs().maxCoeff() <
            1e-12 * (1.0 + expected.cwiseAbs().maxCoeff()));
      REQUIRE(analytic.forward_dynamics(q, dq, tau, expected).ok());
      REQUIRE(recursive->forward_dynamics(q, dq, tau, got).ok());
      CHECK((got - expected).cwiseAbs().maxCoeff() <
            1e-12 * (1.0 + expected.cwiseAbs().maxCoeff()));
      // M a + C(q,dq) v + G in one pass against the closed form's terms.
      Vector c(2), g(2);
      analytic.coriolis_product(q, dq, v, c);
      analytic.gravity(q, g);
      expected = m * a + c + g;
      REQUIRE(recursive->inverse_dynamics_with_reference_velocity(q, dq, a, v, got).ok());
      CHECK((got - expected).cwiseAbs().maxCoeff() <
            1e-12 * (1.0 + expected.cwiseAbs().maxCoeff()));
    }
  }
}

TEST_CASE("serial chain: M is symmetric positive definite and dM/dt - 2C is skew-symmetric",
          "[serial_chain][arms]") {
  for (const auto& arm : test::shipped_arms()) {
    INFO(arm.name);
    const auto model = test::urdf_model(arm);
    const Eigen::Index n = model->dof();
    std::mt19937 rng(17);
    for (unsigned k = 0; k < 20; ++k) {
      const Vector q = test::random_configuration(arm, k);
      const Vector dq = test::uniform_vector(rng, n, 1.5);
      const Matrix m = test::mass_matrix_at(*model, q);
      CHECK((m - m.transpose()).cwiseAbs().maxCoeff() == 0.0);
      const Eigen::SelfAdjointEigenSolver<Matrix> eigen(m);
      CHECK(eigen.eigenvalues().minCoeff() > 0.0);
      // dM/dt along dq by central differences (error ~ h^2 |d3M|), against 2C.
      const double h = 1e-5;
      const Matrix m_dot =
          (test::mass_matrix_at(*model, q + h * dq) - test::mass_matrix_at(*model, q - h * dq)) /
          (2.0 * h);
      Matrix c(n, n);
      model->coriolis_matrix(q, dq, c);
      const Matrix n_matrix = m_dot - 2.0 * c;
      CHECK((n_matrix + n_matrix.transpose()).cwiseAbs().maxCoeff() <
            1e-7 * (1.0 + m.cwiseAbs().maxCoeff()));
    }
  }
}

TEST_CASE("serial chain: a free-swinging arm keeps its energy under RK4 at small steps",
          "[serial_chain][arms]") {
  for (const auto& arm : test::shipped_arms()) {
    INFO(arm.name);
    const auto model = test::urdf_model(arm);
    const Eigen::Index n = model->dof();
    Vector q = test::random_configuration(arm, 2), dq = Vector::Constant(n, 0.5);
    const Vector zero = Vector::Zero(n);
    const auto energy = [&](const Vector& position, const Vector& velocity) {
      return 0.5 * velocity.dot(test::mass_matrix_at(*model, position) * velocity) +
             model->potential_energy(position);
    };
    const auto ddq = [&](const Vector& position, const Vector& velocity) {
      Vector out(n);
      REQUIRE(model->forward_dynamics(position, velocity, zero, out).ok());
      return out;
    };
    const double e0 = energy(q, dq);
    double largest_kinetic = 0.0, drift = 0.0;
    const double h = 2e-4;
    for (int k = 0; k < 2500; ++k) {  // 0.5 s of free motion under gravity
      const Vector k1q = dq, k1v = ddq(q, dq);
      const Vector k2q = dq + 0.5 * h * k1v, k2v = ddq(q + 0.5 * h * k1q, k2q);
      const Vector k3q = dq + 0.5 * h * k2v, k3v = ddq(q + 0.5 * h * k2q, k3q);
      const Vector k4q = dq + h * k3v, k4v = ddq(q + h * k3q, k4q);
      q += h / 6.0 * (k1q + 2.0 * k2q + 2.0 * k3q + k4q);
      dq += h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
      largest_kinetic =
          std::max(largest_kinetic, 0.5 * dq.dot(test::mass_matrix_at(*model, q) * dq));
      drift = std::max(drift, std::abs(energy(q, dq) - e0));
    }
    REQUIRE(largest_kinetic > 1.0);  // the arm swung: the energy moved between its two forms
    CHECK(drift < 1e-8 * largest_kinetic);
  }
}

TEST_CASE("serial chain: chains longer than the fixed-size workspaces equal KDL's",
          "[serial_chain][kdl]") {
  for (const int joints : {12, 13, 16}) {
    INFO(joints << " joints");
    const KDL::Chain chain = long_chain(joints);
    const Eigen::Vector3d gravity(0.3, -1.0, -9.81);
    const Vector armature = Vector::LinSpaced(joints, 0.05, 0.5);
    const KdlChainModel kdl(chain, gravity, armature);
    const auto recursive =
        make_serial_chain_model(std::make_shared<const SerialChain>(chain, gravity, armature));
    REQUIRE(recursive->dof() == joints);
    std::mt19937 rng(23);
    for (int k = 0; k < 10; ++k) {
      const Vector q = test::uniform_vector(rng, joints, 3.0),
                   dq = test::uniform_vector(rng, joints, 1.0),
                   v = test::uniform_vector(rng, joints, 1.0),
                   tau = test::uniform_vector(rng, joints, 10.0);
      const Matrix m = test::mass_matrix_at(kdl, q);
      const double scale = m.cwiseAbs().maxCoeff();
      CHECK((test::mass_matrix_at(*recursive, q) - m).cwiseAbs().maxCoeff() < 1e-10 * scale);
      Vector expected(joints), got(joints);
      kdl.coriolis_product(q, dq, v, expected);
      recursive->coriolis_product(q, dq, v, got);
      CHECK((got - expected).cwiseAbs().maxCoeff() <
            1e-10 * (1.0 + expected.cwiseAbs().maxCoeff()));
      const Plant plant(kdl.clone());
      plant.forward_dynamics(0.0, q, dq, tau, expected);
      REQUIRE(recursive->forward_dynamics(q, dq, tau, got).ok());
      CHECK((got - expected).cwiseAbs().maxCoeff() <
            1e-10 * (1.0 + expected.cwiseAbs().maxCoeff()));
    }
  }
}

TEST_CASE("serial chain: a prismatic joint is refused with its name", "[serial_chain]") {
  KDL::Chain chain;
  chain.addSegment(KDL::Segment(
      KDL::Joint("slide", KDL::Vector::Zero(), KDL::Vector(0, 0, 1), KDL::Joint::TransAxis),
      KDL::Frame::Identity(),
      KDL::RigidBodyInertia(1.0, KDL::Vector::Zero(), KDL::RotationalInertia(1, 1, 1))));
  CHECK_FALSE(SerialChain::supports(chain));
  CHECK_THROWS_WITH(SerialChain(chain, Eigen::Vector3d::Zero(), Vector::Zero(1)),
                    Catch::Contains("'slide' is prismatic"));
}

TEST_CASE("serial chain: every method makes no heap allocation", "[serial_chain][allocation]") {
  for (const auto& arm : test::shipped_arms()) {
    INFO(arm.name);
    const auto model = test::urdf_model(arm);
    const Eigen::Index n = model->dof();
    const Vector q = test::random_configuration(arm, 1), dq = Vector::LinSpaced(n, -1.0, 1.0),
                 v = Vector::LinSpaced(n, 1.0, -0.5), a = Vector::Ones(n);
    Vector out(n);
    Matrix m(n, n);
    bool solved = true;
    double energy = 0.0;
    const AllocationCounter counter;
    for (int k = 0; k < 10; ++k) {
      model->mass_matrix(q, m);
      model->coriolis_product(q, dq, v, out);
      model->coriolis_product(q, dq, dq, out);
      model->gravity(q, out);
      energy += model->potential_energy(q);
      solved = model->inverse_dynamics(q, dq, a, out).ok() && solved;
      solved = model->inverse_dynamics_with_reference_velocity(q, dq, a, v, out).ok() && solved;
      solved = model->forward_dynamics(q, dq, a, out).ok() && solved;
    }
    CHECK(counter.count() == 0);
    CHECK(solved);
    CHECK(std::isfinite(energy));
  }
}
