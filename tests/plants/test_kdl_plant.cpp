// n-DOF plants from URDF through KDL: agreement with the analytic two-link arm, the rigid-body
// properties on a three-link chain, and the errors a bad URDF gets.
#include <catch2/catch.hpp>

#include <random>

#include <Eigen/Eigenvalues>

#include "core/diagnostics/allocation_counter.hpp"
#include "core/error.hpp"
#include "core/execute/run_executor.hpp"
#include "core/model/plant.hpp"
#include "core/scenario/disturbance.hpp"
#include "core/scenario/reference_trajectory.hpp"
#include "core/sim/simulator.hpp"
#include "core/suite/suite.hpp"
#include "plants/kdl_chain_model.hpp"
#include "plants/two_link_arm.hpp"
#include "plants/urdf_chain.hpp"
#include "support/free_response.hpp"
#include "support/model_terms.hpp"
#include "support/suite_runs.hpp"
#include "support/test_paths.hpp"

using namespace ctrlbench;

namespace {

KdlChainModel paper_arm_from_urdf(double mass_scale) {
  const UrdfChain loaded = load_urdf_chain(test::source_path("plants/models/two_link_arm.urdf"));
  const std::vector<double> scale(loaded.links.size(), mass_scale);
  const std::vector<double> one(loaded.links.size(), 1.0);
  return KdlChainModel(scaled_chain(loaded, LinkScaling{scale, one, one}),
                       Eigen::Vector3d(0, -9.8, 0), Vector::Constant(2, 5.0));
}

KdlChainModel three_link() {
  const UrdfChain loaded = load_urdf_chain(test::data_path("planar_three_link.urdf"));
  Vector armature(3);
  armature << 0.3, 0.2, 0.1;
  return KdlChainModel(loaded.chain, Eigen::Vector3d(0, -9.81, 0), armature);
}

}  // namespace

TEST_CASE("urdf-arm: KDL and the analytic two-link arm agree to 1e-10", "[kdl][plant]") {
  for (double scale : {1.0, 0.8}) {
    const KdlChainModel kdl = paper_arm_from_urdf(scale);
    const TwoLinkArm analytic(scale == 1.0 ? TwoLinkArmParameters::paper_nominal()
                                           : TwoLinkArmParameters::paper_true());
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> value(-4.0, 4.0);
    for (int k = 0; k < 100; ++k) {
      const Vector q = Eigen::Vector2d(value(rng), value(rng));
      const Vector dq = Eigen::Vector2d(value(rng), value(rng));
      const Vector v = Eigen::Vector2d(value(rng), value(rng));
      CHECK(
          (test::mass_matrix_at(kdl, q) - test::mass_matrix_at(analytic, q)).cwiseAbs().maxCoeff() <
          1e-10);
      Vector a(2), b(2);
      kdl.coriolis_product(q, dq, dq, a);
      analytic.coriolis_product(q, dq, dq, b);
      CHECK((a - b).cwiseAbs().maxCoeff() < 1e-10);
      kdl.coriolis_product(q, dq, v, a);  // polarization against the Christoffel matrix
      Matrix c(2, 2);
      analytic.coriolis_matrix(q, dq, c);
      CHECK((a - c * v).cwiseAbs().maxCoeff() < 1e-10);
      kdl.gravity(q, a);
      analytic.gravity(q, b);
      CHECK((a - b).cwiseAbs().maxCoeff() < 1e-10);
      CHECK(kdl.potential_energy(q) == Approx(analytic.potential_energy(q)).margin(1e-10));
    }
  }
}

TEST_CASE("urdf-arm: the paper run on the URDF arm matches the analytic arm",
          "[kdl][paper][long]") {
  const Suite suite = load_suite(test::data_path("urdf_paper_arm.json"));
  const RunResult urdf = execute_run(suite.runs[0]);
  REQUIRE(urdf.status == RunStatus::kOk);
  const RunResult& analytic = test::shipped_suite("paper").result("ic-1.0");
  const double gap = (urdf.log->q() - analytic.log->q()).cwiseAbs().maxCoeff();
  INFO("max |q_urdf - q_analytic| = " << gap);
  CHECK(gap < 1e-8);
  CHECK(urdf.metrics["settling_time"][0]["max"] == analytic.metrics["settling_time"][0]["max"]);
}

TEST_CASE("kdl chain: M symmetric positive definite, dM/dt - 2C skew, G = dP/dq", "[kdl][plant]") {
  const KdlChainModel arm = three_link();
  REQUIRE(arm.dof() == 3);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> value(-3.0, 3.0);
  const double h = 1e-6;
  for (int k = 0; k < 50; ++k) {
    Vector q(3), dq(3);
    q << value(rng), value(rng), value(rng);
    dq << value(rng), value(rng), value(rng);
    const Matrix m = test::mass_matrix_at(arm, q);
    CHECK((m - m.transpose()).cwiseAbs().maxCoeff() < 1e-12);
    CHECK(Eigen::SelfAdjointEigenSolver<Matrix>(m).eigenvalues().minCoeff() > 0.0);
    const Matrix dm =
        (test::mass_matrix_at(arm, q + h * dq) - test::mass_matrix_at(arm, q - h * dq)) / (2 * h);
    Matrix c(3, 3);
    arm.coriolis_matrix(q, dq, c);
    const Matrix n = dm - 2.0 * c;
    CHECK((n + n.transpose()).cwiseAbs().maxCoeff() < 1e-7);
    Vector g(3);
    arm.gravity(q, g);
    for (int i = 0; i < 3; ++i) {
      Vector qp = q, qm = q;
      qp[i] += h;
      qm[i] -= h;
      CHECK((arm.potential_energy(qp) - arm.potential_energy(qm)) / (2 * h) ==
            Approx(g[i]).margin(1e-6));
    }
  }
}

TEST_CASE("kdl chain: RK4 conserves energy with u = 0 over 5 s", "[kdl][plant][sim]") {
  const Plant plant(std::make_unique<KdlChainModel>(three_link()));
  const auto energy = test::free_response_energy(plant, {0.5, -1.0, 0.7, 1.5, -2.0, 3.0}, 5.0);
  double worst = 0.0;
  for (double e : energy)
    worst = std::max(worst, std::abs(e - energy.front()) / std::abs(energy.front()));
  INFO("worst relative energy drift " << worst);
  CHECK(worst < 1e-8);
}

TEST_CASE("kdl chain: forward dynamics makes no heap allocation", "[kdl][allocation]") {
  const Plant plant(std::make_unique<KdlChainModel>(three_link()));
  Vector q(3), dq(3), tau(3), ddq(3);
  q << 0.1, 0.2, 0.3;
  dq << 1.0, -1.0, 0.5;
  tau << 1.0, 2.0, 3.0;
  plant.forward_dynamics(0.0, q, dq, tau, ddq);
  AllocationCounter counter;
  for (int k = 0; k < 100; ++k) plant.forward_dynamics(0.0, q, dq, tau, ddq);
  CHECK(counter.count() == 0);
}

TEST_CASE("urdf: bad files get a clear error naming the file", "[kdl][errors]") {
  CHECK_THROWS_WITH(load_urdf_chain("/nonexistent/arm.urdf"),
                    Catch::Contains("/nonexistent/arm.urdf") && Catch::Contains("cannot read"));
  CHECK_THROWS_WITH(load_urdf_chain(test::data_path("branching.urdf")),
                    Catch::Contains("not a serial chain") && Catch::Contains("base"));
  CHECK_THROWS_WITH(load_urdf_chain(test::data_path("malformed.urdf")),
                    Catch::Contains("not a valid URDF"));
  const UrdfChain loaded = load_urdf_chain(test::data_path("planar_three_link.urdf"));
  CHECK(loaded.joint_names == std::vector<std::string>{"j1", "j2", "j3"});
  CHECK(loaded.effort_limit == std::vector<double>{80, 50, 20});
}
