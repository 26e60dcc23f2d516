// Parameter uncertainty of the true plant: per-link factors on mass, centre of mass and inertia
// (explicit or seeded), and a payload picked up at a given time. Each is checked against a model
// built independently: the analytic two-link arm with the changed parameter, or the closed-form
// rotational-inertia part of a planar arm's mass matrix.
#include <catch2/catch.hpp>

#include <cmath>
#include <numeric>

#include "core/execute/run_executor.hpp"
#include "core/model/plant.hpp"
#include "core/suite/suite.hpp"
#include "plants/kdl_chain_model.hpp"
#include "plants/link_scaling.hpp"
#include "plants/two_link_arm.hpp"
#include "plants/urdf_chain.hpp"
#include "support/model_terms.hpp"
#include "support/test_paths.hpp"

using namespace ctrlbench;

namespace {

const std::string kPaperArmUrdf = test::source_path("plants/models/two_link_arm.urdf");

LinkScalingParameters scaling_params(const nlohmann::json& given) {
  const auto& parameters = link_scaling_parameters();
  return parameters.values(parameters.schema().resolve(given, "true", 0));
}

KdlChainModel paper_arm(const LinkScaling& scaling, const Payload* payload = nullptr) {
  const UrdfChain loaded = load_urdf_chain(kPaperArmUrdf);
  return KdlChainModel(scaled_chain(loaded, scaling, payload), Eigen::Vector3d(0, -9.8, 0),
                       Vector::Constant(2, 5.0));
}

/// Largest difference of M, C dq and G between two models at a few states.
double model_difference(const RigidBodyModel& a, const RigidBodyModel& b) {
  double worst = 0.0;
  const Eigen::Index n = a.dof();
  for (int k = 0; k < 20; ++k) {
    const Vector q = Vector::Random(n) * 3.0, dq = Vector::Random(n) * 2.0;
    Vector ca(n), cb(n), ga(n), gb(n);
    a.coriolis_product(q, dq, dq, ca);
    b.coriolis_product(q, dq, dq, cb);
    a.gravity(q, ga);
    b.gravity(q, gb);
    worst = std::max(
        {worst, (test::mass_matrix_at(a, q) - test::mass_matrix_at(b, q)).cwiseAbs().maxCoeff(),
         (ca - cb).cwiseAbs().maxCoeff(), (ga - gb).cwiseAbs().maxCoeff()});
  }
  return worst;
}

Suite payload_suite(const nlohmann::json& plant) {
  nlohmann::json run = {{"id", "p"},
                        {"plant", plant},
                        {"controller", {{"type", "aptbc"}, {"params", {{"kappa", 0.4}}}}},
                        {"disturbance", {{"type", "paper"}}},
                        {"initial_state", {{"q", {1, 1}}, {"dq", {0.1, 0.1}}}},
                        {"horizon", 4}};
  return parse_suite({{"runs", {run}}}, "inline.json");
}

}  // namespace

TEST_CASE("link scaling: explicit mass and com factors equal the analytic arm with those values",
          "[uncertainty][kdl]") {
  // The paper arm's links are point masses at the link ends, so a mass factor on link i is m_i
  // scaled, and a com factor s on the last link moves its mass to s l2: the analytic arm with
  // l2 -> s l2 (the joint positions do not move).
  TwoLinkArmParameters p = TwoLinkArmParameters::paper_nominal();
  p.m1 *= 0.7;
  p.m2 *= 1.3;
  p.l2 *= 0.5;
  const KdlChainModel kdl = paper_arm(LinkScaling{{0.7, 1.3}, {1.0, 0.5}, {1.0, 1.0}});
  CHECK(model_difference(kdl, TwoLinkArm(p)) < 1e-10);
}

TEST_CASE("link scaling: an inertia factor adds (s - 1) I_zz to the planar mass matrix",
          "[uncertainty][kdl]") {
  // For a planar arm about z, link k's rotational inertia about its centre of mass enters M as
  // I_zz,k in every entry (i, j) with i, j <= the joint that moves link k.
  const UrdfChain loaded = load_urdf_chain(test::data_path("planar_three_link.urdf"));
  REQUIRE(loaded.link_names == std::vector<std::string>{"l1", "l2", "l3", "tool_flange"});
  const double izz[4] = {0.06, 0.025, 0.004, 0.0001};  // from the fixture
  const int moved_by[4] = {0, 1, 2, 2};                // tool_flange is fixed to l3
  const std::vector<double> one(4, 1.0), factor = {2.0, 0.5, 3.0, 1.5};
  const KdlChainModel base(scaled_chain(loaded, {one, one, one}), Eigen::Vector3d::Zero(),
                           Vector::Zero(3));
  const KdlChainModel scaled(scaled_chain(loaded, {one, one, factor}), Eigen::Vector3d::Zero(),
                             Vector::Zero(3));
  Matrix expected = Matrix::Zero(3, 3);
  for (int k = 0; k < 4; ++k) {
    expected.topLeftCorner(moved_by[k] + 1, moved_by[k] + 1).array() += (factor[k] - 1.0) * izz[k];
  }
  for (int trial = 0; trial < 10; ++trial) {
    const Vector q = Vector::Random(3) * 3.0;
    CHECK((test::mass_matrix_at(scaled, q) - test::mass_matrix_at(base, q) - expected)
              .cwiseAbs()
              .maxCoeff() < 1e-12);
  }
}

TEST_CASE("link scaling: seeded factors repeat, stay in range and have the stated spread",
          "[uncertainty]") {
  const std::vector<std::string> names(20000, "link");
  const auto draw = [&](const nlohmann::json& given) {
    return link_scaling(scaling_params(given), names, "true");
  };
  const LinkScaling a = draw({{"mass_spread", 0.2}, {"com_spread", 0.1}, {"spread_seed", 7}});
  const LinkScaling b = draw({{"mass_spread", 0.2}, {"com_spread", 0.1}, {"spread_seed", 7}});
  const LinkScaling c = draw({{"mass_spread", 0.2}, {"com_spread", 0.1}, {"spread_seed", 8}});
  CHECK(a.mass == b.mass);
  CHECK(a.com == b.com);
  CHECK(a.mass != c.mass);
  const auto moments = [](const std::vector<double>& v) {
    const double mean = std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
    double var = 0.0;
    for (double x : v) var += (x - mean) * (x - mean);
    return std::pair{mean, std::sqrt(var / static_cast<double>(v.size()))};
  };
  // Uniform in [1 - s, 1 + s]: mean 1, standard deviation s / sqrt(3).
  CHECK(*std::min_element(a.mass.begin(), a.mass.end()) >= 0.8);
  CHECK(*std::max_element(a.mass.begin(), a.mass.end()) <= 1.2);
  CHECK(moments(a.mass).first == Approx(1.0).margin(0.005));
  CHECK(moments(a.mass).second == Approx(0.2 / std::sqrt(3.0)).epsilon(0.02));
  CHECK(moments(a.com).second == Approx(0.1 / std::sqrt(3.0)).epsilon(0.02));
  CHECK(moments(a.inertia).second == 0.0);  // no spread asked for
  // Normal truncated at 3 sigma: standard deviation 0.98659 s.
  const LinkScaling n = draw({{"inertia_spread", 0.1}, {"spread_distribution", "normal"}});
  CHECK(moments(n.inertia).first == Approx(1.0).margin(0.003));
  CHECK(moments(n.inertia).second == Approx(0.98659 * 0.1).epsilon(0.02));
  CHECK(*std::min_element(n.inertia.begin(), n.inertia.end()) >= 0.7);
  // A spread on one quantity does not move the draws of another.
  const LinkScaling d = draw({{"mass_spread", 0.2}, {"spread_seed", 7}});
  CHECK(d.mass == a.mass);
  CHECK_THROWS_WITH(link_scaling(scaling_params({{"mass_scale", {1, 2, 3}}}), {"a", "b"}, "true"),
                    Catch::Contains("true.mass_scale") && Catch::Contains("one per link (a, b)"));
}

TEST_CASE("payload: a point load on the last link equals the analytic arm with a heavier m2",
          "[uncertainty][kdl]") {
  // Link 2's frame is at joint 2 with its mass at (0.8, 0, 0): a payload there adds to m2.
  Payload payload;
  payload.mass = 0.3;
  payload.com = Eigen::Vector3d(0.8, 0.0, 0.0);
  const std::vector<double> one(2, 1.0);
  TwoLinkArmParameters p = TwoLinkArmParameters::paper_nominal();
  p.m2 += 0.3;
  CHECK(model_difference(paper_arm({one, one, one}, &payload), TwoLinkArm(p)) < 1e-10);
}

TEST_CASE("payload: the true plant switches at the given time, and only then", "[uncertainty]") {
  const Suite with = payload_suite({{"payload", {{"mass", 0.5}, {"time", 2.0}}}});
  const Suite without = payload_suite(nlohmann::json::object());
  const RunResult a = execute_run(with.runs[0]);
  const RunResult b = execute_run(without.runs[0]);
  REQUIRE(a.status == RunStatus::kOk);
  REQUIRE(b.status == RunStatus::kOk);
  const auto& t = a.log->time();
  double before = 0.0, after = 0.0;
  for (Eigen::Index r = 0; r < a.log->q().rows(); ++r) {
    const double d = (a.log->q().row(r) - b.log->q().row(r)).cwiseAbs().maxCoeff();
    double& side = t[static_cast<std::size_t>(r)] < 2.0 ? before : after;
    side = std::max(side, d);
  }
  CHECK(before == 0.0);
  CHECK(after > 1e-6);
  CHECK(with.runs[0].resolved_json()["plant"]["payload"]["mass"] == 0.5);

  // The analytic arm's links are point masses: an offset load has no place in it.
  CHECK_THROWS_WITH(payload_suite({{"payload", {{"mass", 0.5}, {"com", {0.1, 0, 0}}}}}),
                    Catch::Contains("runs[0].plant.payload") &&
                        Catch::Contains("point mass at the tip of link 2"));
  CHECK_THROWS_WITH(
      payload_suite({{"payload", {{"mass", 0.5}, {"time", 0.0015}}}}),
      Catch::Contains("runs[0].plant.payload.time") && Catch::Contains("multiple of log_period"));
  CHECK_THROWS_WITH(payload_suite({{"payload", {{"mass", -1.0}}}}),
                    Catch::Contains("runs[0].plant.payload.mass") && Catch::Contains("mass > 0"));
}

TEST_CASE("urdf-arm: per-link factors and seeded spreads from the suite", "[uncertainty][kdl]") {
  const auto suite = [](const nlohmann::json& truth) {
    nlohmann::json plant = {
        {"type", "urdf-arm"},
        {"true", truth},
        {"nominal", {{"file", kPaperArmUrdf}, {"armature", 5}, {"gravity", {0, -9.8, 0}}}}};
    return payload_suite(plant);
  };
  nlohmann::json truth = {{"file", kPaperArmUrdf},
                          {"armature", 5},
                          {"gravity", {0, -9.8, 0}},
                          {"mass_spread", 0.2},
                          {"spread_seed", 3}};
  const PlantModels a = suite(truth).runs[0].plant.build();
  const PlantModels b = suite(truth).runs[0].plant.build();
  CHECK(model_difference(*a.truth, *b.truth) == 0.0);
  CHECK(model_difference(*a.truth, *a.nominal) > 1e-3);
  truth["spread_seed"] = 4;
  CHECK(model_difference(*suite(truth).runs[0].plant.build().truth, *a.truth) > 1e-3);
  truth["mass_scale"] = {1, 2, 3};
  CHECK_THROWS_WITH(suite(truth), Catch::Contains("runs[0].plant.true.mass_scale") &&
                                      Catch::Contains("expected 1 or 2 numbers"));
}
