// The sensor model of sampled-data runs (noise, encoder quantisation, filtered finite difference,
// delay) and the actuator rate limit.
#include <catch2/catch.hpp>

#include <cmath>

#include "core/diagnostics/allocation_counter.hpp"
#include "core/execute/run_executor.hpp"
#include "core/sim/sensor_model.hpp"
#include "core/suite/suite.hpp"
#include "support/suite_runs.hpp"

using namespace ctrlbench;

namespace {

RunSpec sampled_run(const nlohmann::json& extra, double horizon = 10.0) {
  nlohmann::json run = {{"id", "s"},
                        {"controller", {{"type", "aptbc"}}},
                        {"disturbance", {{"type", "paper"}}},
                        {"initial_state", {{"q", {1, 1}}, {"dq", {0.1, 0.1}}}},
                        {"horizon", horizon},
                        {"mode", "sampled-data"},
                        {"control_period", 1e-3}};
  run.merge_patch(extra);
  return parse_suite({{"runs", {run}}}, "inline.json").runs[0];
}

}  // namespace

TEST_CASE("sensing: an ideal sensor reproduces the paper's sampled-data run exactly", "[sensing]") {
  const RunResult ideal = execute_run(sampled_run({{"sensing", nlohmann::json::object()}}));
  const RunResult& paper = test::shipped_suite("paper-sampled").result("ic-1.0");
  REQUIRE(ideal.status == RunStatus::kOk);
  CHECK((ideal.log->q() - paper.log->q()).cwiseAbs().maxCoeff() == 0.0);
  CHECK((ideal.log->torque() - paper.log->torque()).cwiseAbs().maxCoeff() == 0.0);
}

TEST_CASE("sensing: the same seed gives the same run, another seed another", "[sensing]") {
  const nlohmann::json noisy = {
      {"sensing", {{"position_noise", 1e-4}, {"velocity_noise", 1e-3}, {"seed", 7}}}};
  nlohmann::json other = noisy;
  other["sensing"]["seed"] = 8;
  const RunResult a = execute_run(sampled_run(noisy, 1.0));
  const RunResult b = execute_run(sampled_run(noisy, 1.0));
  const RunResult c = execute_run(sampled_run(other, 1.0));
  REQUIRE(a.status == RunStatus::kOk);
  CHECK((a.log->torque() - b.log->torque()).cwiseAbs().maxCoeff() == 0.0);
  CHECK((a.log->torque() - c.log->torque()).cwiseAbs().maxCoeff() > 0.0);
  CHECK(a.metrics.is_object());
}

TEST_CASE("sensor model: noise level, quantisation, delay and finite difference", "[sensing]") {
  SECTION("Gaussian noise has the requested standard deviation") {
    SensorSettings s;
    s.position_noise = {0.01, 0.002};
    SensorModel sensor(s, 2, 1e-3);
    Vector q = Eigen::Vector2d(0.5, -0.5), dq = Vector::Zero(2), qm(2), dqm(2);
    double sum2[2] = {0, 0};
    const int samples = 40000;
    for (int k = 0; k < samples; ++k) {
      sensor.measure(q, dq, qm, dqm);
      for (int i = 0; i < 2; ++i) sum2[i] += (qm[i] - q[i]) * (qm[i] - q[i]);
      REQUIRE(dqm == dq);
    }
    CHECK(std::sqrt(sum2[0] / samples) == Approx(0.01).epsilon(0.03));
    CHECK(std::sqrt(sum2[1] / samples) == Approx(0.002).epsilon(0.03));
  }
  SECTION("an encoder rounds q to its resolution") {
    SensorSettings s;
    s.position_resolution = 2 * M_PI / 4096;
    SensorModel sensor(s, 1, 1e-3);
    Vector q(1), dq = Vector::Zero(1), qm(1), dqm(1);
    for (int k = 0; - 2.0 + 0.0137 * k < 2.0; ++k) {
      const double v = -2.0 + 0.0137 * k;
      q[0] = v;
      sensor.measure(q, dq, qm, dqm);
      CHECK(std::abs(qm[0] - v) <= s.position_resolution / 2 + 1e-15);
      CHECK(std::abs(std::remainder(qm[0], s.position_resolution)) < 1e-12);
    }
  }
  SECTION("a delay of k periods returns the sample taken k periods earlier") {
    SensorSettings s;
    s.delay_periods = 3;
    SensorModel sensor(s, 1, 1e-3);
    Vector q(1), dq(1), qm(1), dqm(1);
    for (int k = 0; k < 20; ++k) {
      q[0] = k;
      dq[0] = -k;
      sensor.measure(q, dq, qm, dqm);
      CHECK(qm[0] == std::max(0, k - 3));
      CHECK(dqm[0] == -std::max(0, k - 3));
    }
  }
  SECTION("the filtered finite difference of a ramp converges to its slope") {
    SensorSettings s;
    s.velocity = VelocitySource::kFiniteDifference;
    s.velocity_filter_cutoff = 50.0;
    SensorModel sensor(s, 1, 1e-3);
    Vector q(1), dq = Vector::Zero(1), qm(1), dqm(1);
    for (int k = 0; k <= 500; ++k) {  // 0.5 s = 157 filter time constants
      q[0] = 0.8 * 1e-3 * k;
      sensor.measure(q, dq, qm, dqm);
    }
    CHECK(dqm[0] == Approx(0.8).epsilon(1e-9));
  }
}

TEST_CASE("sensor model: a measurement makes no heap allocation", "[sensing][allocation]") {
  SensorSettings s;
  s.position_noise = {1e-3, 1e-3};
  s.position_resolution = 1e-4;
  s.velocity = VelocitySource::kFiniteDifference;
  s.delay_periods = 2;
  SensorModel sensor(s, 2, 1e-3);
  Vector q = Eigen::Vector2d(0.1, 0.2), dq = Vector::Zero(2), qm(2), dqm(2);
  AllocationCounter counter;
  for (int k = 0; k < 1000; ++k) sensor.measure(q, dq, qm, dqm);
  CHECK(counter.count() == 0);
}

TEST_CASE("actuator rate limit: the applied torque slews at most rate * Tc per period",
          "[sensing][actuator]") {
  const double rate = 2000.0;  // N m/s: 2 N m per 1 ms period
  const RunResult r = execute_run(sampled_run({{"actuator", {{"rate_limit", rate}}}}, 1.0));
  REQUIRE(r.status == RunStatus::kOk);
  const auto u = r.log->torque();
  CHECK(u.row(0).cwiseAbs().maxCoeff() <= rate * 1e-3 + 1e-12);  // starts from 0
  double largest = 0.0;
  for (Eigen::Index k = 1; k < u.rows(); ++k) {
    largest = std::max(largest, (u.row(k) - u.row(k - 1)).cwiseAbs().maxCoeff());
  }
  CHECK(largest <= rate * 1e-3 + 1e-9);
  CHECK(largest > 0.5 * rate * 1e-3);  // the limit is reached: the paper's start asks for more
}

TEST_CASE("sensing and rate limits need sampled-data mode", "[sensing][errors]") {
  const auto continuous = [](const nlohmann::json& extra) {
    nlohmann::json run = {
        {"id", "c"}, {"controller", {{"type", "pd"}}}, {"initial_state", {{"q", {1, 1}}}}};
    run.merge_patch(extra);
    return parse_suite({{"runs", {run}}}, "inline.json");
  };
  CHECK_THROWS_WITH(continuous({{"sensing", {{"delay", 1}}}}),
                    Catch::Contains("runs[0].sensing") && Catch::Contains("sampled-data"));
  CHECK_THROWS_WITH(
      continuous({{"actuator", {{"rate_limit", 10}}}}),
      Catch::Contains("runs[0].actuator.rate_limit") && Catch::Contains("sampled-data"));
  CHECK_THROWS_WITH(parse_suite({{"runs",
                                  {{{"id", "x"},
                                    {"controller", {{"type", "pd"}}},
                                    {"initial_state", {{"q", {1, 1}}}},
                                    {"mode", "sampled-data"},
                                    {"sensing", {{"velocity", "guessed"}}}}}}},
                                "inline.json"),
                    Catch::Contains("allowed: measured, finite-difference"));
}
