// The recursive dynamics of the URDF arms (plants/serial_chain, the urdf-arm default) against
// MuJoCo on their MJCF twins, a third implementation: M by mj_fullM, C(q,dq) v and G by mj_rne
// (through the MuJoCo model's coriolis_product and gravity), ddq by mj_forward, at random states
// within the joint limits. The twins carry the URDFs' numbers in full precision (urdf_to_mjcf.py).
// MuJoCo's compiler stores a "fullinertia" in its principal axes, found by an iterative
// eigensolver: the Panda's off-diagonal inertias come back with relative errors of about 1e-8,
// which M^-1 amplifies in ddq. There the bound is 1e-7 (1e-6 on ddq), and KDL's gap to MuJoCo
// is measured beside it: the same size, so the difference is the twin's, not the recursion's.
#include <catch2/catch.hpp>

#include <random>

#include "core/model/plant.hpp"
#include "support/model_terms.hpp"
#include "support/shipped_arms.hpp"

using namespace ctrlbench;

namespace {

/// The largest relative differences of a model from MuJoCo's twin over random states.
struct GapToMujoco {
  double mass = 0.0, coriolis = 0.0, gravity = 0.0, ddq = 0.0;
};

GapToMujoco gap_to_mujoco(const test::ShippedArm& arm, const RigidBodyModel& model,
                          const RigidBodyModel& mujoco) {
  const Eigen::Index n = model.dof();
  const Plant mujoco_plant(mujoco.clone());
  std::mt19937 rng(29);
  GapToMujoco gap;
  for (unsigned k = 0; k < 30; ++k) {
    const Vector q = test::random_configuration(arm, 100 + k);
    const Vector dq = test::uniform_vector(rng, n, 1.5), v = test::uniform_vector(rng, n, 1.5);
    const Vector tau = test::uniform_vector(rng, n, 10.0);
    const Matrix m = test::mass_matrix_at(mujoco, q);
    gap.mass = std::max(gap.mass, (test::mass_matrix_at(model, q) - m).cwiseAbs().maxCoeff() /
                                      m.cwiseAbs().maxCoeff());
    Vector expected(n), got(n);
    mujoco.coriolis_product(q, dq, v, expected);
    model.coriolis_product(q, dq, v, got);
    gap.coriolis = std::max(gap.coriolis, test::relative_gap(got, expected));
    mujoco.gravity(q, expected);
    model.gravity(q, got);
    gap.gravity = std::max(gap.gravity, test::relative_gap(got, expected));
    REQUIRE(mujoco_plant.forward_dynamics(0.0, q, dq, tau, expected).ok());
    const Plant plant(model.clone());
    REQUIRE(plant.forward_dynamics(0.0, q, dq, tau, got).ok());
    gap.ddq = std::max(gap.ddq, test::relative_gap(got, expected));
  }
  return gap;
}

}  // namespace

TEST_CASE("serial chain: M, C v, G and ddq equal MuJoCo's on the MJCF twins",
          "[serial_chain][mujoco][arms]") {
  for (const auto& arm : test::shipped_arms()) {
    INFO(arm.name);
    const auto recursive = test::urdf_model(arm);
    const auto kdl = test::urdf_model(arm, {{"dynamics", "kdl"}});
    const auto mujoco = test::mjcf_model(arm);
    REQUIRE(mujoco->dof() == recursive->dof());
    const GapToMujoco gap = gap_to_mujoco(arm, *recursive, *mujoco);
    const GapToMujoco kdl_gap = gap_to_mujoco(arm, *kdl, *mujoco);
    INFO("worst relative differences: M " << gap.mass << ", C v " << gap.coriolis << ", G "
                                          << gap.gravity << ", ddq " << gap.ddq << " (KDL: M "
                                          << kdl_gap.mass << ", ddq " << kdl_gap.ddq << ")");
    const bool principal_axes_rounded = arm.name == "panda";
    const double bound = principal_axes_rounded ? 1e-7 : 1e-10;
    CHECK(gap.mass < bound);
    CHECK(gap.coriolis < bound);
    CHECK(gap.gravity < bound);
    CHECK(gap.ddq < (principal_axes_rounded ? 1e-6 : 1e-10));
    if (principal_axes_rounded) {
      CHECK(gap.mass < 1.1 * kdl_gap.mass);
      CHECK(gap.ddq < 1.1 * kdl_gap.ddq);
    }
  }
}
