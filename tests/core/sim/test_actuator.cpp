// The actuator (core/sim/actuator.hpp) against hand-computed clamps and slews, and its limit in
// runs: the applied torque never exceeds it, the commanded one is logged beside it, and the
// saturation metrics count what the log shows.
#include <catch2/catch.hpp>

#include <stdexcept>

#include "core/execute/run_executor.hpp"
#include "core/sim/actuator.hpp"
#include "core/suite/suite.hpp"

using namespace ctrlbench;

namespace {

SimulationSettings limits(std::vector<double> torque, std::vector<double> rate,
                          double control_period = 1e-3) {
  SimulationSettings s;
  s.torque_limit = std::move(torque);
  s.torque_rate_limit = std::move(rate);
  s.control_period = control_period;
  return s;
}

Vector vector2(double a, double b) { return Eigen::Vector2d(a, b); }

}  // namespace

TEST_CASE("actuator: saturation clamps each joint to its own limit, and no limit passes through",
          "[sim][actuator]") {
  const Actuator limited(2, limits({50.0, 40.0}, {}));
  Vector delivered(2);
  limited.saturate(vector2(120.0, -7.0), delivered);
  CHECK(delivered == vector2(50.0, -7.0));
  limited.saturate(vector2(-60.0, 45.0), delivered);
  CHECK(delivered == vector2(-50.0, 40.0));
  limited.saturate(vector2(50.0, -40.0), delivered);  // on the limit: unchanged
  CHECK(delivered == vector2(50.0, -40.0));
  CHECK(limited.has_torque_limit());

  const Actuator unlimited(2);
  unlimited.saturate(vector2(1e9, -1e9), delivered);
  CHECK(delivered == vector2(1e9, -1e9));
  CHECK_FALSE(unlimited.has_torque_limit());
}

TEST_CASE("actuator: a held torque moves by at most rate x period from zero, after the clamp",
          "[sim][actuator]") {
  // 1000 N m/s over 1 ms: 1 N m per control instant on joint 1; joint 2 without a slew limit
  // worth the name (1e9 N m/s).
  Actuator actuator(2, limits({50.0, 40.0}, {1000.0, 1e9}));
  CHECK(actuator.held() == vector2(0.0, 0.0));
  actuator.hold(vector2(3.5, 100.0));
  CHECK(actuator.held() == vector2(1.0, 40.0));  // joint 2: clamped to 40 first
  actuator.hold(vector2(3.5, 100.0));
  CHECK(actuator.held() == vector2(2.0, 40.0));
  actuator.hold(vector2(3.5, -100.0));
  CHECK(actuator.held() == vector2(3.0, -40.0));
  actuator.hold(vector2(3.5, 0.0));
  CHECK(actuator.held() == vector2(3.5, 0.0));  // within one step: lands on the command
  actuator.hold(vector2(-80.0, 0.0));           // clamped to -50, then one step down
  CHECK(actuator.held() == vector2(2.5, 0.0));
  actuator.release();
  CHECK(actuator.held() == vector2(0.0, 0.0));
}

TEST_CASE("actuator: a limit needs one value per joint", "[sim][actuator][errors]") {
  CHECK_THROWS_AS(Actuator(2, limits({50.0}, {})), std::invalid_argument);
  CHECK_THROWS_AS(Actuator(2, limits({}, {1.0, 2.0, 3.0})), std::invalid_argument);
  CHECK_NOTHROW(Actuator(2, limits({}, {})));
}

TEST_CASE("actuator limit: applied torque is clamped and saturation is reported",
          "[sim][actuator]") {
  const nlohmann::json doc = nlohmann::json::parse(R"({"runs": [{"id": "sat",
      "controller": {"type": "aptbc"}, "disturbance": {"type": "paper"},
      "initial_state": {"q": [3, -2], "dq": [0.1, 0.1]}, "horizon": 5,
      "mode": "sampled-data", "control_period": 1e-3,
      "actuator": {"torque_limit": [50, 40]}}]})");
  const Suite suite = parse_suite(doc, "inline.json");
  REQUIRE(suite.runs[0].settings.torque_limit == std::vector<double>{50.0, 40.0});
  const RunResult r = execute_run(suite.runs[0]);
  REQUIRE(r.status == RunStatus::kOk);
  const auto applied = r.log->torque();
  const auto commanded = r.log->commanded_torque();
  const double limit[2] = {50.0, 40.0};
  double time_at_limit[2] = {0, 0}, excess[2] = {0, 0};
  long long saturated = 0;
  for (Eigen::Index k = 0; k < applied.rows(); ++k) {
    bool any = false;
    for (int i = 0; i < 2; ++i) {
      REQUIRE(std::abs(applied(k, i)) <= limit[i]);
      if (std::abs(commanded(k, i)) > limit[i]) {
        any = true;
        CHECK(std::abs(applied(k, i)) == limit[i]);
        excess[i] = std::max(excess[i], std::abs(commanded(k, i)) - limit[i]);
        if (k + 1 < applied.rows()) time_at_limit[i] += 1e-3;
      } else {
        CHECK(applied(k, i) == commanded(k, i));
      }
    }
    saturated += any ? 1 : 0;
  }
  REQUIRE(saturated > 0);  // the far start does hit the limit
  const auto& m = r.metrics.at("saturation");
  for (int i = 0; i < 2; ++i) {
    CHECK(m.at("time_at_limit")[i].get<double>() == Approx(time_at_limit[i]).margin(1e-9));
    CHECK(m.at("largest_excess")[i].get<double>() == Approx(excess[i]));
    CHECK(m.at("fraction_at_limit")[i].get<double>() == Approx(time_at_limit[i] / 5.0));
  }
  CHECK(m.at("saturated_samples").get<long long>() == saturated);
  CHECK(r.metrics.at("peak_torque").at("max").get<double>() <= 50.0);
}

TEST_CASE("actuator limit: none by default, and a bad limit is refused",
          "[sim][actuator][errors]") {
  const auto run = [](const nlohmann::json& actuator) {
    nlohmann::json r = {{"id", "a"},
                        {"controller", {{"type", "pd"}}},
                        {"initial_state", {{"q", {1, 1}}}},
                        {"horizon", 0.01}};
    if (!actuator.is_null()) r["actuator"] = actuator;
    return parse_suite({{"runs", {r}}}, "inline.json");
  };
  const Suite plain = run(nullptr);
  CHECK(plain.runs[0].settings.torque_limit.empty());
  CHECK(execute_run(plain.runs[0]).metrics.at("saturation").is_null());
  CHECK_THROWS_WITH(run({{"torque_limit", 0}}), Catch::Contains("runs[0].actuator.torque_limit") &&
                                                    Catch::Contains("torque_limit > 0"));
  CHECK_THROWS_WITH(run({{"torque_limt", 5}}), Catch::Contains("did you mean 'torque_limit'"));
}
