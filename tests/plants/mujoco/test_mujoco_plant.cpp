// The MuJoCo backend against the analytic two-link arm of the paper: the rigid-body terms
// (mj_fullM, qfrc_bias), the engine's accelerations, and whole paper runs with MuJoCo as the true
// plant, both inside ctrlbench's RK4 and stepped by MuJoCo itself.
#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>

#include "core/diagnostics/allocation_counter.hpp"
#include "core/execute/run_executor.hpp"
#include "core/files/text_file.hpp"
#include "core/model/physics_engine.hpp"
#include "core/model/plant.hpp"
#include "core/suite/suite.hpp"
#include "plants/two_link_arm.hpp"
#include "support/free_response.hpp"
#include "support/model_terms.hpp"
#include "support/suite_runs.hpp"
#include "support/test_paths.hpp"

using namespace ctrlbench;

namespace {

const std::string kTwin = test::source_path("plants/models/two_link_arm.xml").string();

nlohmann::json mujoco_plant(const nlohmann::json& truth_extra = nlohmann::json::object()) {
  nlohmann::json truth = {{"file", kTwin}, {"mass_scale", 0.8}};
  truth.update(truth_extra);
  return {{"type", "mujoco-arm"}, {"true", truth}, {"nominal", {{"file", kTwin}}}};
}

/// The paper suite's run ic-1.0 with its plant replaced and `overrides` merged in.
Suite paper_run(const nlohmann::json& plant, const nlohmann::json& overrides = {}) {
  nlohmann::json document =
      nlohmann::json::parse(read_text_file(test::source_path("benchmarks/suites/paper.json")));
  nlohmann::json run = document["runs"][1];
  REQUIRE(run["id"] == "ic-1.0");
  if (!plant.is_null()) {
    document["defaults"].erase("plant");
    run["plant"] = plant;
  }
  if (!overrides.is_null()) run.merge_patch(overrides);
  document["runs"] = nlohmann::json::array({run});
  return parse_suite(document, test::source_path("benchmarks/suites/paper.json").string());
}

PlantModels build(const nlohmann::json& plant) { return paper_run(plant).runs[0].plant.build(); }

template <typename A, typename B>
double max_abs_difference(const A& a, const B& b) {
  return (a - b).cwiseAbs().maxCoeff();
}

}  // namespace

TEST_CASE("mujoco: mj_fullM and qfrc_bias of the MJCF twin equal the analytic arm", "[mujoco]") {
  const PlantModels models = build(mujoco_plant());
  const TwoLinkArm truth(TwoLinkArmParameters::paper_true());
  const TwoLinkArm nominal(TwoLinkArmParameters::paper_nominal());
  const RigidBodyModel* pairs[2][2] = {{models.truth.get(), &truth},
                                       {models.nominal.get(), &nominal}};
  double worst = 0.0;
  for (auto& pair : pairs) {
    const RigidBodyModel& mj = *pair[0];
    const RigidBodyModel& exact = *pair[1];
    for (int k = 0; k < 50; ++k) {
      const Vector q = 3.0 * Vector::Random(2), dq = 2.0 * Vector::Random(2), v = Vector::Random(2);
      Vector a(2), b(2);
      worst = std::max(
          worst, max_abs_difference(test::mass_matrix_at(mj, q), test::mass_matrix_at(exact, q)));
      mj.coriolis_product(q, dq, v, a);
      exact.coriolis_product(q, dq, v, b);
      worst = std::max(worst, (a - b).cwiseAbs().maxCoeff());
      mj.gravity(q, a);
      exact.gravity(q, b);
      worst = std::max(worst, (a - b).cwiseAbs().maxCoeff());
      Matrix ca(2, 2), cb(2, 2);
      mj.coriolis_matrix(q, dq, ca);
      exact.coriolis_matrix(q, dq, cb);
      worst = std::max(worst, max_abs_difference(ca, cb));
      // Potential energies agree up to their constant.
      const Vector zero = Vector::Zero(2);
      const double mj_rise = mj.potential_energy(q) - mj.potential_energy(zero);
      const double exact_rise = exact.potential_energy(q) - exact.potential_energy(zero);
      REQUIRE(exact_rise != 0.0);
      worst = std::max(worst, std::abs(mj_rise - exact_rise));
    }
  }
  CHECK(worst < 1e-10);
}

TEST_CASE("mujoco: the engine's accelerations equal the analytic forward dynamics", "[mujoco]") {
  const PlantModels models = build(mujoco_plant());
  const Plant engine(models.truth->clone());
  const Plant exact(std::make_unique<TwoLinkArm>(TwoLinkArmParameters::paper_true()));
  double worst = 0.0;
  for (int k = 0; k < 50; ++k) {
    const Vector q = 3.0 * Vector::Random(2), dq = 2.0 * Vector::Random(2),
                 tau = 20.0 * Vector::Random(2);
    Vector a(2), b(2);
    engine.forward_dynamics(0.0, q, dq, tau, a);
    exact.forward_dynamics(0.0, q, dq, tau, b);
    worst = std::max(worst, (a - b).cwiseAbs().maxCoeff());
  }
  CHECK(worst < 1e-10);
}

TEST_CASE("mujoco: the model is its own physics engine, at the file's timestep",
          "[mujoco][engine]") {
  const PlantModels models = build(mujoco_plant());
  const PhysicsEngine* engine = models.truth->physics_engine();
  REQUIRE(engine != nullptr);
  CHECK(engine->timestep() == 0.0005);  // <option timestep="0.0005"> of the file
  CHECK(engine_timestep(*models.truth) == 0.0005);
  CHECK(models.truth->direct_methods().forward_dynamics);
  CHECK_FALSE(models.truth->direct_methods().inverse_dynamics);
  CHECK(Plant(models.truth->clone()).engine_timestep() == 0.0005);
  const PlantModels stepped = build(mujoco_plant({{"timestep", 0.001}}));
  CHECK(engine_timestep(*stepped.truth) == 0.001);
}

TEST_CASE("mujoco: model terms, engine dynamics and engine steps allocate nothing",
          "[mujoco][realtime]") {
  const PlantModels models = build(mujoco_plant());
  const Plant plant(models.truth->clone());
  Vector q = Vector::Constant(2, 0.3), dq = Vector::Constant(2, -0.2), tau = Vector::Ones(2);
  Vector out(2);
  Matrix m(2, 2);
  plant.forward_dynamics(0.0, q, dq, tau, out);  // warm
  AllocationCounter counter;
  for (int k = 0; k < 100; ++k) {
    models.nominal->mass_matrix(q, m);
    models.nominal->coriolis_product(q, dq, dq, out);
    models.nominal->gravity(q, out);
    plant.forward_dynamics(0.0, q, dq, tau, out);
    plant.engine_step(0.0, q, dq, tau);
  }
  CHECK(counter.count() == 0);
}

TEST_CASE("mujoco: the paper run with MuJoCo as the true plant, inside ctrlbench's RK4",
          "[mujoco][paper][long]") {
  // Same equations, same integrator, same steps: only floating-point rounding differs.
  const RunResult mj = execute_run(paper_run(mujoco_plant()).runs[0]);
  const RunResult& exact = test::shipped_suite("paper").result("ic-1.0");
  REQUIRE(mj.status == RunStatus::kOk);
  CHECK(max_abs_difference(mj.log->q(), exact.log->q()) < 1e-8);
  CHECK(max_abs_difference(mj.log->torque(), exact.log->torque()) < 1e-6);
  CHECK(test::settling_entry(mj.metrics, 0.01)["max"].get<double>() ==
        Approx(test::settling_entry(exact.metrics, 0.01)["max"].get<double>()).margin(1e-3));
}

TEST_CASE("mujoco: the paper run stepped by MuJoCo converges to the analytic sampled-data run",
          "[mujoco][paper][sampled]") {
  // Sampled-data at 1 kHz, torque held. MuJoCo's RK4 holds qfrc_applied, and so the 100 Hz
  // disturbance, over each engine step h, while ctrlbench's RK4 evaluates it at every stage:
  // a first-order error in h. Halving h must halve the difference (seen: 1.09e-6 and 5.3e-7 rad),
  // and at h = 0.25 ms the settling time is within one log period.
  const nlohmann::json sampled = {{"mode", "sampled-data"}, {"control_period", 1e-3}};
  nlohmann::json engine = sampled;
  engine["integrator"] = {{"type", "engine"}};
  const RunResult exact = execute_run(paper_run(nullptr, sampled).runs[0]);
  const auto difference = [&](double h) {
    const RunResult mj = execute_run(paper_run(mujoco_plant({{"timestep", h}}), engine).runs[0]);
    REQUIRE(mj.status == RunStatus::kOk);
    return std::pair{max_abs_difference(mj.log->q(), exact.log->q()),
                     test::settling_entry(mj.metrics, 0.01)["max"].get<double>()};
  };
  const auto [coarse, ts_coarse] = difference(5e-4);
  const auto [fine, ts_fine] = difference(2.5e-4);
  const double ts_exact = test::settling_entry(exact.metrics, 0.01)["max"].get<double>();
  INFO("max |q diff|: h = 0.5 ms " << coarse << ", h = 0.25 ms " << fine << "; Ts " << ts_coarse
                                   << " / " << ts_fine << " against " << ts_exact);
  CHECK(coarse / fine == Approx(2.0).epsilon(0.2));
  CHECK(fine < 1e-5);
  CHECK(std::abs(ts_fine - ts_exact) <= 1e-3 + 1e-12);
}

TEST_CASE("mujoco: joint damping from the MJCF file is viscous friction", "[mujoco]") {
  // The same arm with damping="0.7": MuJoCo's passive force -b dq equals JointFriction with
  // viscous b on the analytic arm.
  std::string xml = read_text_file(kTwin);
  for (std::size_t at = xml.find("armature=\"5\""); at != std::string::npos;
       at = xml.find("armature=\"5\"", at + 1)) {
    xml.insert(at, "damping=\"0.7\" ");
    at += 14;
  }
  const std::string damped = (test::scratch_directory("mujoco") / "two_link_damped.xml").string();
  std::ofstream(damped) << xml;
  const PlantModels models = build({{"type", "mujoco-arm"},
                                    {"true", {{"file", damped}, {"mass_scale", 0.8}}},
                                    {"nominal", {{"file", damped}}}});
  const Plant engine(models.truth->clone());
  JointFriction viscous = JointFriction::from_json(
      JointFriction::schema().resolve({{"viscous", 0.7}}, "friction", 2), 2);
  const Plant exact(std::make_unique<TwoLinkArm>(TwoLinkArmParameters::paper_true()), viscous);
  Vector a(2), b(2);
  for (int k = 0; k < 20; ++k) {
    const Vector q = Vector::Random(2), dq = 3.0 * Vector::Random(2), tau = Vector::Random(2);
    engine.forward_dynamics(0.0, q, dq, tau, a);
    exact.forward_dynamics(0.0, q, dq, tau, b);
    REQUIRE((a - b).cwiseAbs().maxCoeff() < 1e-10);
  }
  const auto energy = test::free_response_energy(engine, {1.0, -0.5, 2.0, -1.0}, 5.0);
  const auto exact_energy = test::free_response_energy(exact, {1.0, -0.5, 2.0, -1.0}, 5.0);
  for (std::size_t k = 0; k < energy.size(); ++k) {
    REQUIRE(energy[k] == Approx(exact_energy[k]).epsilon(1e-9));
  }
  CHECK(energy.back() < energy.front() - 1.0);
}

TEST_CASE("mujoco: a KDL nominal model for the MuJoCo plant, and bad input", "[mujoco]") {
  nlohmann::json plant = mujoco_plant();
  plant["nominal_type"] = "urdf-arm";
  plant["nominal"] = {{"file", test::source_path("plants/models/two_link_arm.urdf").string()},
                      {"armature", 5},
                      {"gravity", {0, -9.8, 0}}};
  const RunResult run = execute_run(paper_run(plant).runs[0]);
  REQUIRE(run.status == RunStatus::kOk);
  const RunResult& exact = test::shipped_suite("paper").result("ic-1.0");
  CHECK(max_abs_difference(run.log->q(), exact.log->q()) < 1e-8);

  CHECK_THROWS_WITH(build(mujoco_plant({{"file", "/nonexistent/arm.xml"}})),
                    Catch::Contains("/nonexistent/arm.xml") && Catch::Contains("true.file"));
  const std::string broken = (test::scratch_directory("mujoco") / "broken.xml").string();
  std::ofstream(broken) << "<mujoco><worldbody><body><joint type=\"free\"/>"
                           "<inertial pos=\"0 0 0\" mass=\"1\" diaginertia=\"1 1 1\"/>"
                           "</body></worldbody></mujoco>";
  CHECK_THROWS_WITH(build(mujoco_plant({{"file", broken}})), Catch::Contains("free or ball"));
  CHECK_THROWS_WITH(paper_run(mujoco_plant(), {{"integrator", {{"type", "engine"}}}}),
                    Catch::Contains("needs mode \"sampled-data\""));
  CHECK_THROWS_WITH(paper_run(nullptr, {{"mode", "sampled-data"},
                                        {"control_period", 1e-3},
                                        {"integrator", {{"type", "engine"}}}}),
                    Catch::Contains("has none"));
}

TEST_CASE("mujoco: a run that blows up in the engine is recorded as diverged", "[mujoco]") {
  // MuJoCo resets a non-finite state to the initial pose; the plant must report it instead.
  nlohmann::json overrides = {
      {"mode", "sampled-data"},
      {"control_period", 1e-3},
      {"integrator", {{"type", "engine"}}},
      {"controller", {{"type", "pd"}, {"params", {{"kp", 1e12}, {"kd", 1e-9}}}}}};
  nlohmann::json document =
      nlohmann::json::parse(read_text_file(test::source_path("benchmarks/suites/paper.json")));
  nlohmann::json run = document["runs"][1];
  run["plant"] = mujoco_plant();
  run.erase("controller");
  run.merge_patch(overrides);
  document["defaults"].erase("controller");
  document["defaults"].erase("plant");
  document["runs"] = nlohmann::json::array({run});
  const Suite suite = parse_suite(document, "inline.json");
  const RunResult result = execute_run(suite.runs[0]);
  CHECK(result.status == RunStatus::kDiverged);
  CHECK(result.outcome.end_time < 10.0);
}
