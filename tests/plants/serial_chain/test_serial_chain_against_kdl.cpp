// The recursive dynamics (plants/serial_chain) against Orocos KDL on the shipped arms, at random
// states: the same chains (read from the same URDFs, with armature and scaled links), two
// independent implementations. KDL forms ddq by M^-1 (tau - C dq - G) with its CRBA and RNEA;
// the serial chain by the articulated-body algorithm. KDL's C(q,dq) v is the polar form of its
// Coriolis force, the serial chain's one pass of its own.
#include <catch2/catch.hpp>

#include <memory>
#include <random>
#include <string>

#include "core/model/plant.hpp"
#include "plants/kdl_chain_model.hpp"
#include "plants/serial_chain/serial_chain.hpp"
#include "plants/serial_chain/serial_chain_model.hpp"
#include "plants/urdf_chain.hpp"
#include "support/model_terms.hpp"
#include "support/shipped_arms.hpp"
#include "support/test_paths.hpp"

using namespace ctrlbench;

namespace {

struct ChainArm {
  std::string file;
  Eigen::Vector3d gravity;
};

const ChainArm kChainArms[] = {
    {"plants/models/planar_three_link.urdf", {0.0, -9.81, 0.0}},
    {"plants/models/puma560.urdf", {0.0, 0.0, -9.81}},
    {"plants/models/panda.urdf", {0.0, 0.0, -9.80665}},
    {"plants/models/two_link_arm.urdf", {0.0, -9.8, 0.0}},
};

struct KdlAndRecursive {
  KDL::Chain chain;
  std::unique_ptr<KdlChainModel> kdl;
  std::unique_ptr<RigidBodyModel> recursive;
};

KdlAndRecursive chain_models_of(const ChainArm& arm, bool scaled) {
  const UrdfChain loaded = load_urdf_chain(test::source_path(arm.file));
  const auto n = static_cast<Eigen::Index>(loaded.joint_names.size());
  const auto links = loaded.link_names.size();
  LinkScaling scaling{std::vector<double>(links, 1.0), std::vector<double>(links, 1.0),
                      std::vector<double>(links, 1.0)};
  Vector armature = Vector::Zero(n);
  if (scaled) {  // link-parameter errors and rotor inertias, as a true plant has them
    for (std::size_t i = 0; i < links; ++i) {
      scaling.mass[i] = 0.8 + 0.05 * static_cast<double>(i);
      scaling.com[i] = 1.1 - 0.03 * static_cast<double>(i);
      scaling.inertia[i] = 0.9 + 0.04 * static_cast<double>(i);
    }
    for (Eigen::Index i = 0; i < n; ++i) armature[i] = 0.1 + 0.2 * static_cast<double>(i);
  }
  KdlAndRecursive m;
  m.chain = scaled_chain(loaded, scaling);
  m.kdl = std::make_unique<KdlChainModel>(m.chain, arm.gravity, armature);
  m.recursive =
      make_serial_chain_model(std::make_shared<const SerialChain>(m.chain, arm.gravity, armature));
  return m;
}

}  // namespace

TEST_CASE("serial chain: M, C v, G, inverse and forward dynamics equal KDL's to 1e-10",
          "[serial_chain][kdl]") {
  for (const ChainArm& arm : kChainArms) {
    for (const bool scaled : {false, true}) {
      INFO(arm.file << (scaled ? ", scaled links and armature" : ""));
      const KdlAndRecursive m = chain_models_of(arm, scaled);
      const Eigen::Index n = m.kdl->dof();
      REQUIRE(m.recursive->dof() == n);
      std::mt19937 rng(11);
      for (int k = 0; k < 25; ++k) {
        const Vector q = test::uniform_vector(rng, n, 3.0);
        const Vector dq = test::uniform_vector(rng, n, 2.0);
        const Vector v = test::uniform_vector(rng, n, 2.0);
        const Vector a = test::uniform_vector(rng, n, 5.0);
        Matrix m_kdl(n, n), m_rec(n, n);
        m.kdl->mass_matrix(q, m_kdl);
        m.recursive->mass_matrix(q, m_rec);
        CHECK(test::relative_gap(m_rec, m_kdl) < 1e-10);

        Vector kdl_out(n), rec_out(n);
        m.kdl->gravity(q, kdl_out);
        m.recursive->gravity(q, rec_out);
        CHECK(test::relative_gap(rec_out, kdl_out) < 1e-10);

        m.kdl->coriolis_product(q, dq, dq, kdl_out);
        m.recursive->coriolis_product(q, dq, dq, rec_out);
        CHECK(test::relative_gap(rec_out, kdl_out) < 1e-10);

        m.kdl->coriolis_product(q, dq, v, kdl_out);
        m.recursive->coriolis_product(q, dq, v, rec_out);
        CHECK(test::relative_gap(rec_out, kdl_out) < 1e-10);

        // M a + C(q,dq) v + G in one pass, against KDL's terms.
        Vector c_kdl(n), g_kdl(n);
        m.kdl->coriolis_product(q, dq, v, c_kdl);
        m.kdl->gravity(q, g_kdl);
        kdl_out = m_kdl * a + c_kdl + g_kdl;
        REQUIRE(m.recursive->inverse_dynamics_with_reference_velocity(q, dq, a, v, rec_out).ok());
        CHECK(test::relative_gap(rec_out, kdl_out) < 1e-10);

        REQUIRE(m.kdl->inverse_dynamics(q, dq, a, kdl_out).ok());
        REQUIRE(m.recursive->inverse_dynamics(q, dq, a, rec_out).ok());
        CHECK(test::relative_gap(rec_out, kdl_out) < 1e-10);

        // ddq from the same tau: KDL's by the Plant's M^-1 (tau - C dq - G), ABA's directly.
        const Vector tau = test::uniform_vector(rng, n, 20.0);
        const Plant kdl_plant(m.kdl->clone());
        kdl_plant.forward_dynamics(0.0, q, dq, tau, kdl_out);
        REQUIRE(m.recursive->forward_dynamics(q, dq, tau, rec_out).ok());
        CHECK(test::relative_gap(rec_out, kdl_out) < 1e-10);

        CHECK(std::abs(m.recursive->potential_energy(q) - m.kdl->potential_energy(q)) <
              1e-10 * std::max(1.0, std::abs(m.kdl->potential_energy(q))));
      }
    }
  }
}
