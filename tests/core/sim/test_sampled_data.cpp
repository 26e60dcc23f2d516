// Sampled-data mode: zero-order hold, one controller-state update per period, agreement with
// continuous mode at 1 kHz, and runs on one system independent of each other.
#include <catch2/catch.hpp>

#include <atomic>
#include <cmath>

#include "core/execute/run_executor.hpp"
#include "core/model/plant.hpp"
#include "core/scenario/disturbance.hpp"
#include "core/scenario/reference_trajectory.hpp"
#include "core/sim/simulator.hpp"
#include "core/suite/suite.hpp"
#include "plants/two_link_arm.hpp"
#include "support/suite_runs.hpp"
#include "support/test_paths.hpp"

using namespace ctrlbench;
using ctrlbench::test::settling_entry;
using ctrlbench::test::shipped_suite;

TEST_CASE("sampled-data at 1 kHz agrees with continuous mode on the paper suite",
          "[sampled][paper][long]") {
  // A zero-order hold at Tc = 1 ms acts like a delay of Tc/2. The slowest error dynamics near the
  // band have a rate of about k1 (1-g) |e|^-g = 13 1/s at |e| = 0.01 (kappa = 0.4), so the hold
  // changes the loop by about 13 * 0.5e-3 = 0.7 %: integral metrics within 2 %, settling times
  // within 20 ms (20 control periods; the 0.001 rad band is crossed slowly, hence 50 ms there).
  const auto& continuous = shipped_suite("paper");
  const auto& sampled = shipped_suite("paper-sampled");
  for (const auto& c : continuous.results) {
    const auto& s = sampled.result(c.id);
    INFO(c.id);
    REQUIRE(s.status == RunStatus::kOk);
    const auto& mc = c.metrics;
    const auto& ms = s.metrics;
    CHECK(std::abs(settling_entry(mc, 0.01)["max"].get<double>() -
                   settling_entry(ms, 0.01)["max"].get<double>()) <= 0.020);
    CHECK(std::abs(settling_entry(mc, 0.001)["max"].get<double>() -
                   settling_entry(ms, 0.001)["max"].get<double>()) <= 0.050);
    for (int j = 0; j < 2; ++j) {
      CHECK(ms["rms_error_steady"]["per_joint"][j].get<double>() ==
            Approx(mc["rms_error_steady"]["per_joint"][j].get<double>()).epsilon(0.02));
    }
    CHECK(ms["torque_energy"]["total"].get<double>() ==
          Approx(mc["torque_energy"]["total"].get<double>()).epsilon(0.02));
    CHECK(ms["peak_torque"]["max"].get<double>() ==
          Approx(mc["peak_torque"]["max"].get<double>()).epsilon(0.02));
  }
}

TEST_CASE("sampled-data: torque is held between control instants", "[sampled][sim]") {
  // Log every plant step (1e-4 s) with a 1 ms control period: u changes only at multiples of 1 ms.
  nlohmann::json doc = nlohmann::json::parse(R"({
    "runs": [{"id": "zoh", "controller": {"type": "aptbc"}, "disturbance": {"type": "paper"},
              "initial_state": {"q": [1, 1], "dq": [0.1, 0.1]}, "horizon": 0.05,
              "mode": "sampled-data", "control_period": 1e-3,
              "integrator": {"type": "rk4", "dt": 1e-4}, "log_period": 1e-4}]})");
  const Suite suite = parse_suite(doc, "inline.json");
  const RunResult r = execute_run(suite.runs[0]);
  REQUIRE(r.status == RunStatus::kOk);
  const auto& log = *r.log;
  REQUIRE(log.size() == 501);
  CHECK(r.outcome.control_updates == 51);
  const auto u = log.torque();
  const auto xc = log.controller_state();
  int changes = 0;
  for (Eigen::Index k = 1; k < u.rows(); ++k) {
    const bool control_instant = k % 10 == 0;
    const bool changed = (u.row(k) - u.row(k - 1)).norm() > 0.0;
    const bool state_changed = (xc.row(k) - xc.row(k - 1)).norm() > 0.0;
    if (!control_instant) {
      CHECK_FALSE(changed);
      CHECK_FALSE(state_changed);  // the controller state advances once per period
    }
    changes += changed ? 1 : 0;
  }
  CHECK(changes == 50);
}

TEST_CASE("sampled-data: a run on a system starts from zero held torque, whatever ran before",
          "[sampled][sim]") {
  // With a slew limit the held torque carries over from one control instant to the next, so a
  // run that began from the previous run's torque would differ from one on a fresh system.
  const Plant plant(std::make_unique<TwoLinkArm>(TwoLinkArmParameters::paper_true()));
  const TwoLinkArm nominal(TwoLinkArmParameters::paper_nominal());
  auto controller = ControllerRegistry::instance().create("pd");
  controller->configure(controller->schema().resolve(nullptr, "", 2), nominal);
  auto reference = ReferenceRegistry::instance().create("paper");
  reference->configure(nlohmann::json::object(), 2);
  auto disturbance = DisturbanceRegistry::instance().create("paper");
  disturbance->configure(nlohmann::json::object(), 2);
  SimulationSettings settings;
  settings.mode = SimulationMode::kSampledData;
  settings.horizon = 0.2;
  settings.torque_limit = {50.0, 50.0};
  settings.torque_rate_limit = {5000.0, 5000.0};
  const Simulator simulator(settings);
  const auto run = [&](ClosedLoopSystem& system, const std::atomic<bool>* stop) {
    TrajectoryLog log(2, {}, {}, simulator.expected_samples());
    const SimulationOutcome outcome = simulator.run(system, {1.0, 1.0, 0.1, 0.1}, log, stop);
    return std::make_pair(outcome.status, Matrix(log.torque()));
  };
  ClosedLoopSystem fresh(plant, *controller, *reference, *disturbance, Actuator(2, settings));
  const auto expected = run(fresh, nullptr);
  REQUIRE(expected.first == RunStatus::kOk);

  ClosedLoopSystem reused(plant, *controller, *reference, *disturbance, Actuator(2, settings));
  const std::atomic<bool> stop{true};
  REQUIRE(run(reused, &stop).first == RunStatus::kInterrupted);  // at the first log instant
  REQUIRE_FALSE(reused.actuator().held().isZero());
  const auto again = run(reused, nullptr);
  CHECK(again.first == RunStatus::kOk);
  CHECK(again.second == expected.second);
}
