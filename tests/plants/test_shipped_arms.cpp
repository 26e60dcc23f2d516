// Every n-DOF arm shipped in plants/models, as the KDL plant a suite builds from it: M symmetric
// positive definite at random states within the joint limits, energy conserved by the free arm
// (u = 0, no friction), energy lost with friction, and the planar three-link arm against its
// modified-DH model; the robots suite keeps every arm inside its joint limits.
#include <catch2/catch.hpp>

#include <Eigen/Eigenvalues>

#include "core/control/controller.hpp"
#include "core/diagnostics/allocation_counter.hpp"
#include "core/model/plant.hpp"
#include "core/scenario/reference_trajectory.hpp"
#include "core/suite/suite.hpp"
#include "plants/urdf_chain.hpp"
#include "support/free_response.hpp"
#include "support/mdh_arm.hpp"
#include "support/shipped_arms.hpp"
#include "support/test_paths.hpp"

using namespace ctrlbench;

namespace {

OdeState start(const test::ShippedArm& arm, unsigned seed) {
  const Vector q = test::random_configuration(arm, seed);
  OdeState x(static_cast<std::size_t>(2 * q.size()), 0.5);  // dq = 0.5 rad/s on every joint
  std::copy(q.data(), q.data() + q.size(), x.begin());
  return x;
}

}  // namespace

TEST_CASE("shipped arms: M is symmetric positive definite within the joint limits", "[kdl][arms]") {
  for (const auto& arm : test::shipped_arms()) {
    INFO(arm.name);
    const auto model = test::urdf_model(arm);
    for (unsigned k = 0; k < 50; ++k) {
      const Vector q = test::random_configuration(arm, k);
      Matrix m(model->dof(), model->dof());
      model->mass_matrix(q, m);
      REQUIRE((m - m.transpose()).cwiseAbs().maxCoeff() < 1e-12 * m.cwiseAbs().maxCoeff());
      const Eigen::SelfAdjointEigenSolver<Matrix> eigen(m);
      REQUIRE(eigen.eigenvalues().minCoeff() > 0.0);
    }
  }
}

TEST_CASE("shipped arms: the free arm conserves energy, and friction dissipates it",
          "[kdl][arms][sim]") {
  for (const auto& arm : test::shipped_arms()) {
    INFO(arm.name);
    const Plant free(test::urdf_model(arm));
    const OdeState x0 = start(arm, 3);
    const auto energy = test::free_response_energy(free, x0, 1.0);
    double drift = 0.0;
    for (double e : energy) drift = std::max(drift, std::abs(e - energy.front()));
    // RK4 at 0.1 ms: the drift is round-off and truncation, far below the energy exchanged.
    CHECK(drift < 1e-6 * std::max(1.0, std::abs(energy.front())));

    const auto n = static_cast<std::size_t>(free.dof());
    const JointFriction friction = JointFriction::from_json(
        JointFriction::schema().resolve({{"viscous", 0.5}, {"coulomb", 0.2}}, "friction", n),
        free.dof());
    const Plant rubbing(test::urdf_model(arm), friction);
    const auto lossy = test::free_response_energy(rubbing, x0, 1.0);
    for (std::size_t k = 1; k < lossy.size(); ++k) {
      REQUIRE(lossy[k] <= lossy[k - 1] + 1e-9 * std::max(1.0, std::abs(lossy.front())));
    }
    CHECK(lossy.back() < lossy.front());
  }
}

TEST_CASE("planar three-link arm: KDL matches its modified-DH model", "[kdl][arms]") {
  // Siciliano et al.'s link repeated: 55 kg (link and next motor) with the com at 6/11 m and
  // 11.136 kg m^2 about it, twice, then the bare 50 kg link; armature 100 kg m^2.
  const auto link = [](double a, double mass, double c, double izz) {
    return test::MdhLink{
        0.0, a, 0.0, mass, {c, 0, 0}, Eigen::Vector3d(1e-6, izz, izz).asDiagonal().toDenseMatrix()};
  };
  const test::MdhArm independent(
      {link(0, 55, 6.0 / 11.0,
            10 + 50 * std::pow(0.5 - 6.0 / 11.0, 2) + 5 * std::pow(1 - 6.0 / 11.0, 2)),
       link(1, 55, 6.0 / 11.0,
            10 + 50 * std::pow(0.5 - 6.0 / 11.0, 2) + 5 * std::pow(1 - 6.0 / 11.0, 2)),
       link(1, 50, 0.5, 10)},
      Eigen::Vector3d(0, -9.81, 0));
  const auto& arm = test::shipped_arms().front();
  REQUIRE(arm.name == "planar_three_link");
  const auto kdl = test::urdf_model(arm);
  for (unsigned k = 0; k < 20; ++k) {
    const Vector q = test::random_configuration(arm, k);
    Matrix m(3, 3);
    kdl->mass_matrix(q, m);
    const Matrix expected = independent.mass(q) + 100.0 * Matrix::Identity(3, 3);
    CHECK((m - expected).cwiseAbs().maxCoeff() < 1e-6);
    Vector g(3);
    kdl->gravity(q, g);
    CHECK((g - independent.gravity_torque(q)).cwiseAbs().maxCoeff() < 1e-5);
  }
  // The largest static gravity torques the effort limits are based on, links horizontal.
  Vector g(3);
  kdl->gravity(Vector::Zero(3), g);
  CHECK(g[0] == Approx(2354.4));
  CHECK(g[1] == Approx(1030.05));
  CHECK(g[2] == Approx(245.25));
}

TEST_CASE("robots suite: every reference and initial state stays inside the arm's joint limits",
          "[arms][suite]") {
  const Suite suite = load_suite(test::source_path("benchmarks/suites/robots.json"));
  REQUIRE(suite.runs.size() == 42);
  for (const RunSpec& run : suite.runs) {
    INFO(run.id);
    const UrdfChain arm =
        load_urdf_chain(run.plant.base_directory / run.plant.truth.at("file").get<std::string>());
    auto reference = ReferenceRegistry::instance().create(run.reference.type);
    reference->configure(run.reference.params, run.plant.dof);
    ReferenceSample sample(run.plant.dof);
    for (int k = 0; k * 1e-2 <= run.settings.horizon; ++k) {
      reference->evaluate(k * 1e-2, sample);
      for (Eigen::Index i = 0; i < run.plant.dof; ++i) {
        const auto j = static_cast<std::size_t>(i);
        REQUIRE(sample.qd[i] > arm.lower_limit[j]);
        REQUIRE(sample.qd[i] < arm.upper_limit[j]);
        REQUIRE(run.q0[i] > arm.lower_limit[j]);
        REQUIRE(run.q0[i] < arm.upper_limit[j]);
      }
    }
    // The realistic runs use the datasheet limits the URDF carries (the PUMA URDF has none).
    if (!run.settings.torque_limit.empty() && arm.robot_name != "puma560_akb") {
      CHECK(run.settings.torque_limit == arm.effort_limit);
    }
  }
}

TEST_CASE("shipped arms: every controller's update on the KDL nominal model allocates nothing",
          "[arms][allocation]") {
  for (const auto& arm : test::shipped_arms()) {
    const auto nominal = test::urdf_model(arm);
    const Eigen::Index n = nominal->dof();
    const auto dof = static_cast<std::size_t>(n);
    auto reference = ReferenceRegistry::instance().create("sinusoid");
    reference->configure(reference->schema().resolve(nullptr, "", dof), n);
    for (const auto& name : ControllerRegistry::instance().names()) {
      INFO(arm.name << " " << name);
      auto controller = ControllerRegistry::instance().create(name);
      controller->configure(controller->schema().resolve(nullptr, "", dof), *nominal);
      ReferenceSample ref(n);
      Vector q(n), dq(n), u(n), xc = Vector::Zero(controller->state_size()),
                                dxc = Vector::Zero(controller->state_size());
      std::size_t allocations = 0;
      {
        AllocationCounter counter;
        for (int k = 0; k < 50; ++k) {
          reference->evaluate(1e-2 * k, ref);
          q = ref.qd + 0.1 * Vector::Constant(n, std::cos(0.3 * k));
          dq = ref.dqd;
          const ControllerInput in{1e-2 * k, q, dq, ref, xc};
          ControllerOutput out{u, dxc};
          controller->compute(in, out);
        }
        allocations = counter.count();
      }
      CHECK(allocations == 0);
      CHECK(u.allFinite());
    }
  }
}
