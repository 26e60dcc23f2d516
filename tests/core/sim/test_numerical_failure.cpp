// Runs that blow up, take too long, or meet a failing model end as records (diverged, timeout or
// error, with time and reason), never as a crash or a hang; and the suite goes on to its next run.
#include <catch2/catch.hpp>

#include <chrono>
#include <cmath>
#include <fstream>
#include <sstream>

#include "app/app.hpp"
#include "core/execute/run_executor.hpp"
#include "core/model/plant.hpp"
#include "core/scenario/disturbance.hpp"
#include "core/scenario/reference_trajectory.hpp"
#include "core/sim/simulator.hpp"
#include "core/suite/suite.hpp"
#include "plants/two_link_arm.hpp"
#include "support/test_controllers.hpp"
#include "support/test_paths.hpp"

using namespace ctrlbench;
using Json = nlohmann::json;

namespace {

/// The paper's true arm, whose direct forward dynamics reports a solver failure from its
/// (fail_after + 1)-th call on, as a model's solver would.
class FailingArm final : public RigidBodyModel {
 public:
  explicit FailingArm(long long fail_after) : fail_after_(fail_after) {}
  Eigen::Index dof() const override { return 2; }
  void mass_matrix(const ConstVectorRef& q, MatrixRef mass) const override {
    arm_.mass_matrix(q, mass);
  }
  void coriolis_matrix(const ConstVectorRef& q, const ConstVectorRef& dq,
                       MatrixRef coriolis) const override {
    arm_.coriolis_matrix(q, dq, coriolis);
  }
  void coriolis_product(const ConstVectorRef& q, const ConstVectorRef& dq, const ConstVectorRef& v,
                        VectorRef out) const override {
    arm_.coriolis_product(q, dq, v, out);
  }
  void gravity(const ConstVectorRef& q, VectorRef gravity) const override {
    arm_.gravity(q, gravity);
  }
  double potential_energy(const ConstVectorRef& q) const override {
    return arm_.potential_energy(q);
  }
  std::unique_ptr<RigidBodyModel> clone() const override {
    return std::make_unique<FailingArm>(fail_after_);
  }
  DirectMethods direct_methods() const override { return {.forward_dynamics = true}; }
  SolverStatus forward_dynamics(const ConstVectorRef& q, const ConstVectorRef& dq,
                                const ConstVectorRef& tau, VectorRef ddq) const override {
    if (++calls_ > fail_after_) return {"the test solver gave up"};
    return arm_.forward_dynamics(q, dq, tau, ddq);
  }

 private:
  TwoLinkArm arm_{TwoLinkArmParameters::paper_true()};
  long long fail_after_;
  mutable long long calls_ = 0;
};

/// u = 0 on `plant` from q = (1, 1), over 0.1 s, logged every 1 ms.
SimulationOutcome free_run(const Plant& plant, SimulationSettings settings) {
  test::ZeroTorqueController controller;
  auto reference = ReferenceRegistry::instance().create("sinusoid");
  reference->configure(reference->schema().resolve(nullptr, "", 2), 2);
  auto none = DisturbanceRegistry::instance().create("none");
  ClosedLoopSystem system(plant, controller, *reference, *none);
  settings.horizon = 0.1;
  settings.log_period = 1e-3;
  const Simulator simulator(settings);
  TrajectoryLog log(2, {}, {}, simulator.expected_samples());
  return simulator.run(system, {1.0, 1.0, 0.0, 0.0}, log);
}

/// One run on the paper's arm; `edit` changes it.
RunSpec run_of(const std::function<void(Json&)>& edit) {
  Json run = {{"id", "r"},
              {"controller", {{"type", "pd"}}},
              {"disturbance", {{"type", "paper"}}},
              {"initial_state", {{"q", {1.0, 1.0}}, {"dq", {0.1, 0.1}}}},
              {"horizon", 2.0}};
  edit(run);
  return parse_suite({{"runs", {run}}}, "numerical.json").runs.front();
}

void check_stopped(const RunResult& r, RunStatus status, double horizon) {
  INFO(r.outcome.reason);
  CHECK(r.status == status);
  CHECK(r.metrics.is_null());
  CHECK(r.outcome.end_time >= 0.0);
  CHECK(r.outcome.end_time < horizon);
  CHECK_FALSE(r.outcome.reason.empty());
  REQUIRE_FALSE(r.outcome.last_finite_state.empty());
  for (const double v : r.outcome.last_finite_state) CHECK(std::isfinite(v));
}

}  // namespace

TEST_CASE("numerical failure: a gain of 1e12 diverges under RK4", "[numerical][divergence]") {
  const RunResult r = execute_run(run_of([](Json& run) {
    run["controller"]["params"] = {{"kp", 1e12}, {"kd", 1e6}};
  }));
  check_stopped(r, RunStatus::kDiverged, 2.0);
}

TEST_CASE("numerical failure: a near-singular inertia matrix diverges, with RK4 and dopri5",
          "[numerical][divergence]") {
  for (const char* integrator : {"rk4", "dopri5"}) {
    INFO(integrator);
    const auto start = std::chrono::steady_clock::now();
    const RunResult r = execute_run(run_of([&](Json& run) {
      // Link masses of a microgram and no rotor inertia, against a controller tuned for the
      // paper's arm: M is about 1e-9 of the nominal, so the accelerations are a billion times
      // too large.
      run["plant"] = {{"true", {{"m1", 1e-9}, {"m2", 1e-9}, {"J1", 0.0}, {"J2", 0.0}}}};
      run["integrator"] = {{"type", integrator}, {"dt", 1e-4}};
    }));
    check_stopped(r, RunStatus::kDiverged, 2.0);
    // Not a hang: an adaptive integrator that shrinks its step is stopped by the collapse rule.
    CHECK(std::chrono::steady_clock::now() - start < std::chrono::seconds(30));
  }
}

TEST_CASE("numerical failure: a controller tuned to diverge, and one whose state explodes",
          "[numerical][divergence]") {
  // APTBC with Ts = 1e-3 s: gains near 3e4, numerically unstable at a 1e-4 s step.
  check_stopped(execute_run(run_of([](Json& run) {
                  run["controller"] = {{"type", "aptbc"}, {"params", {{"Ts", 1e-3}}}};
                })),
                RunStatus::kDiverged, 2.0);
  // A state bound of 1.2: the reference takes joint 2 to 2 rad, so the run crosses the bound.
  const RunResult bounded = execute_run(run_of([](Json& run) {
    run["initial_state"]["q"] = {1.1, 1.1};
    run["divergence"] = {{"max_state_norm", 1.2}};
  }));
  check_stopped(bounded, RunStatus::kDiverged, 2.0);
  CHECK_THAT(bounded.outcome.reason, Catch::Contains("exceeds max_state_norm = 1.2"));
}

TEST_CASE("wall-clock budget: a run over it is recorded as timeout", "[numerical][timeout]") {
  const RunResult r = execute_run(run_of([](Json& run) {
    run["horizon"] = 20.0;
    run["wall_time_limit"] = 0.01;
  }));
  check_stopped(r, RunStatus::kTimeout, 20.0);
  CHECK_THAT(r.outcome.reason, Catch::Contains("wall-clock budget of 0.01 s"));
  CHECK(r.wall_seconds < 1.0);
  // Without a budget, the same run finishes.
  CHECK(execute_run(run_of([](Json& run) { run["horizon"] = 0.5; })).status == RunStatus::kOk);
}

TEST_CASE("numerical failure: the suite goes on after each kind of stop", "[numerical][cli]") {
  const Json suite = {
      {"defaults", {{"initial_state", {{"q", {1.0, 1.0}}, {"dq", {0.1, 0.1}}}}, {"horizon", 1.0}}},
      {"runs",
       {{{"id", "huge-gain"}, {"controller", {{"type", "pd"}, {"params", {{"kp", 1e12}}}}}},
        {{"id", "singular"},
         {"controller", {{"type", "pd"}}},
         {"plant", {{"true", {{"m1", 1e-9}, {"m2", 1e-9}, {"J1", 0.0}, {"J2", 0.0}}}}}},
        {{"id", "budget"},
         {"controller", {{"type", "aptbc"}}},
         {"horizon", 20.0},
         {"wall_time_limit", 0.01}},
        {{"id", "fine"}, {"controller", {{"type", "aptbc"}}}}}}};
  const auto dir = test::scratch_directory("numerical-suite");
  const auto file = dir / "suite.json";
  std::ofstream(file) << suite.dump();
  std::ostringstream out, err;
  const int code = cli::run_cli({"run", file.string(), "--out", (dir / "out").string()}, out, err);
  INFO(err.str());
  REQUIRE(code == cli::kSuccess);
  const Json report = Json::parse(test::file_text(dir / "out" / "report.json"));
  CHECK(report.at("runs")[0].at("status") == "diverged");
  CHECK(report.at("runs")[1].at("status") == "diverged");
  CHECK(report.at("runs")[2].at("status") == "timeout");
  CHECK(report.at("runs")[2].at("timeout").at("reason").get<std::string>().find("budget") !=
        std::string::npos);
  CHECK(report.at("runs")[3].at("status") == "ok");
  CHECK_THAT(err.str(), Catch::Contains("huge-gain diverged at t =") &&
                            Catch::Contains("budget timeout at t ="));
}

TEST_CASE("a model's solver failure ends the run as an error, with the model's reason",
          "[numerical][sim]") {
  SECTION("RK4, continuous") {
    // 4 evaluations per RK4 step and 10 steps of 1e-4 s per log period: the 41st evaluation is the
    // first stage of step 11, which starts at t = 1 ms.
    SimulationSettings settings;
    settings.dt = 1e-4;
    const Plant plant(std::make_unique<FailingArm>(40));
    const SimulationOutcome outcome = free_run(plant, settings);
    CHECK(outcome.status == RunStatus::kError);
    CHECK(outcome.end_time == 1e-3);
    CHECK(outcome.integrator_steps == 11);
    CHECK(outcome.rhs_evaluations == 44);  // the step's four stages ran, none after
    CHECK_THAT(outcome.reason, Catch::Contains("the plant's model failed") &&
                                   Catch::Contains("the test solver gave up"));
    REQUIRE(outcome.last_finite_state.size() == 4);
    for (const double v : outcome.last_finite_state) CHECK(std::isfinite(v));
  }
  SECTION("Dormand-Prince, sampled-data") {
    SimulationSettings settings;
    settings.mode = SimulationMode::kSampledData;
    settings.integrator = IntegratorType::kDopri5;
    const Plant plant(std::make_unique<FailingArm>(100));
    const SimulationOutcome outcome = free_run(plant, settings);
    CHECK(outcome.status == RunStatus::kError);
    CHECK(outcome.end_time < 0.1);
    CHECK(outcome.rhs_evaluations > 100);
    CHECK_THAT(outcome.reason, Catch::Contains("the test solver gave up"));
  }
  SECTION("a run that never calls the failing method is not touched") {
    const Plant plant(std::make_unique<FailingArm>(1000000));
    CHECK(free_run(plant, SimulationSettings{}).status == RunStatus::kOk);
  }
}

TEST_CASE("integrator \"engine\" without a physics engine is an error, not a crash",
          "[numerical][sim]") {
  const Plant plant(std::make_unique<TwoLinkArm>(TwoLinkArmParameters::paper_true()));
  SimulationSettings settings;
  settings.integrator = IntegratorType::kEngine;
  settings.mode = SimulationMode::kSampledData;
  const SimulationOutcome sampled = free_run(plant, settings);
  CHECK(sampled.status == RunStatus::kError);
  CHECK(sampled.end_time == 0.0);
  CHECK(sampled.integrator_steps == 0);
  CHECK_THAT(sampled.reason, Catch::Contains("needs a plant with a physics engine"));
}

TEST_CASE("run statuses are written as the report's strings", "[numerical][report]") {
  // README.md, the report: runs[].status is `ok`, `diverged`, `timeout` or `error`.
  CHECK(status_name(RunStatus::kOk) == "ok");
  CHECK(status_name(RunStatus::kDiverged) == "diverged");
  CHECK(status_name(RunStatus::kTimeout) == "timeout");
  CHECK(status_name(RunStatus::kError) == "error");
}
