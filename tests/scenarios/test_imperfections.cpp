// Imperfections of the true plant and the disturbance library: friction only dissipates, seeded
// noise repeats exactly, steps and impulses have the size they are given.
#include <catch2/catch.hpp>

#include <cmath>

#include "core/diagnostics/allocation_counter.hpp"
#include "core/error.hpp"
#include "core/execute/run_executor.hpp"
#include "core/model/joint_friction.hpp"
#include "core/model/plant.hpp"
#include "core/scenario/disturbance.hpp"
#include "core/scenario/reference_trajectory.hpp"
#include "core/sim/simulator.hpp"
#include "core/suite/suite.hpp"
#include "plants/two_link_arm.hpp"
#include "support/free_response.hpp"

using namespace ctrlbench;

namespace {

JointFriction friction(const nlohmann::json& params) {
  return JointFriction::from_json(JointFriction::schema().resolve(params, "friction", 2), 2);
}

std::unique_ptr<Disturbance> disturbance(const std::string& type, const nlohmann::json& params,
                                         Eigen::Index dof = 2) {
  auto d = DisturbanceRegistry::instance().create(type);
  d->configure(d->schema().resolve(params, "params", static_cast<std::size_t>(dof)), dof);
  return d;
}

double at(const Disturbance& d, double t, int joint) {
  Vector out(2);
  const Vector zero = Vector::Zero(2);
  d.evaluate(t, zero, zero, out);
  return out[joint];
}

}  // namespace

TEST_CASE("friction: viscous, smoothed Coulomb and Stribeck terms in closed form",
          "[uncertainty]") {
  const JointFriction f = friction({{"viscous", {0.5, 0.2}},
                                    {"coulomb", {1.0, 0.3}},
                                    {"stribeck", {0.4, 0.0}},
                                    {"stribeck_velocity", 0.2},
                                    {"smoothing_velocity", 0.05}});
  Vector dq(2), out(2);
  dq << 0.3, -1.5;
  f.torque(dq, out);
  CHECK(out[0] == Approx(0.5 * 0.3 + (1.0 + 0.4 * std::exp(-(0.3 / 0.2) * (0.3 / 0.2))) *
                                         std::tanh(0.3 / 0.05)));
  CHECK(out[1] == Approx(0.2 * -1.5 + 0.3 * std::tanh(-1.5 / 0.05)));
  // f dq >= 0 at any speed: friction never adds energy.
  for (int k = -300; k <= 300; ++k) {
    const double v = 0.01 * k;
    dq << v, -v;
    f.torque(dq, out);
    REQUIRE(out.dot(dq) >= 0.0);
  }
}

TEST_CASE("friction: the free arm loses energy monotonically", "[uncertainty][sim]") {
  const Plant plant(std::make_unique<TwoLinkArm>(TwoLinkArmParameters::paper_true()),
                    friction({{"viscous", 0.3}, {"coulomb", 0.5}}));
  const auto energy = test::free_response_energy(plant, {1.0, -0.5, 2.0, -1.0}, 10.0);
  for (std::size_t k = 1; k < energy.size(); ++k) {
    REQUIRE(energy[k] <= energy[k - 1] + 1e-9 * std::abs(energy.front()));
  }
  const double previous = energy.back(), initial = energy.front();
  CHECK(previous < initial - 1.0);
}

TEST_CASE("friction: set per run in the suite, on the true plant only", "[uncertainty]") {
  const auto suite = [](const nlohmann::json& friction_json) {
    nlohmann::json run = {{"id", "f"},
                          {"plant", {{"friction", friction_json}}},
                          {"controller", {{"type", "aptbc"}}},
                          {"initial_state", {{"q", {1, 1}}}},
                          {"horizon", 1}};
    return parse_suite({{"runs", {run}}}, "inline.json");
  };
  const Suite with = suite({{"viscous", 2.0}, {"coulomb", 1.0}});
  CHECK(with.runs[0].resolved_json()["plant"]["friction"]["viscous"] == nlohmann::json({2.0, 2.0}));
  const RunResult a = execute_run(with.runs[0]);
  const RunResult b = execute_run(suite(nullptr).runs[0]);
  REQUIRE(a.status == RunStatus::kOk);
  CHECK((a.log->q() - b.log->q()).cwiseAbs().maxCoeff() > 1e-6);
  CHECK_THROWS_WITH(suite({{"viscous", -1.0}}), Catch::Contains("runs[0].plant.friction.viscous") &&
                                                    Catch::Contains("viscous >= 0"));
  CHECK_THROWS_WITH(suite({{"coulomb_", 1.0}}), Catch::Contains("did you mean 'coulomb'"));
}

TEST_CASE("band-limited noise: the same seed gives the same noise, at the requested RMS",
          "[uncertainty]") {
  const nlohmann::json params = {{"rms", {0.5, 0.1}}, {"cutoff", 10.0}, {"seed", 42}};
  const auto a = disturbance("band-limited-noise", params);
  const auto b = disturbance("band-limited-noise", params);
  nlohmann::json other = params;
  other["seed"] = 43;
  const auto c = disturbance("band-limited-noise", other);
  double sum2[2] = {0, 0};
  double differ = 0.0;
  const int samples = 200000;  // 200 s at 1 kHz
  for (int k = 0; k < samples; ++k) {
    const double t = 1e-3 * k;
    for (int j = 0; j < 2; ++j) {
      const double v = at(*a, t, j);
      REQUIRE(v == at(*b, t, j));
      sum2[j] += v * v;
      differ = std::max(differ, std::abs(v - at(*c, t, j)));
    }
  }
  CHECK(std::sqrt(sum2[0] / samples) == Approx(0.5).epsilon(0.05));
  CHECK(std::sqrt(sum2[1] / samples) == Approx(0.1).epsilon(0.05));
  CHECK(differ > 0.1);
}

TEST_CASE("step, impulse and state-dependent disturbances", "[uncertainty]") {
  const auto step = disturbance("step", {{"joint", 2}, {"amplitude", 3.0}, {"time", 0.5}});
  CHECK(at(*step, 0.49, 1) == 0.0);
  CHECK(at(*step, 0.5, 1) == 3.0);
  CHECK(at(*step, 2.0, 0) == 0.0);
  const auto impulse =
      disturbance("impulse", {{"joint", 1}, {"magnitude", 0.2}, {"time", 1.0}, {"width", 0.01}});
  double area = 0.0;
  for (int k = 0; k < 200000; ++k) area += 1e-5 * at(*impulse, 1e-5 * k, 0);  // 0 .. 2 s
  CHECK(area == Approx(0.2).epsilon(1e-3));
  const auto state =
      disturbance("state-dependent", {{"position_gain", {1.0, 2.0}}, {"velocity_gain", -0.5}});
  Vector q(2), dq(2), out(2);
  q << 0.3, -0.7;
  dq << 1.0, 2.0;
  state->evaluate(0.0, q, dq, out);
  CHECK(out[0] == Approx(std::sin(0.3) - 0.5));
  CHECK(out[1] == Approx(2.0 * std::sin(-0.7) - 1.0));
  CHECK_THROWS_WITH(disturbance("step", {{"joint", 3}}), Catch::Contains("1 <= joint <= 2"));
}

TEST_CASE("friction and the disturbance library evaluate without allocation",
          "[uncertainty][allocation]") {
  const Plant plant(std::make_unique<TwoLinkArm>(TwoLinkArmParameters::paper_true()),
                    friction({{"viscous", 0.3}, {"coulomb", 0.5}, {"stribeck", 0.2}}));
  std::vector<std::unique_ptr<Disturbance>> library;
  library.push_back(disturbance("band-limited-noise", {{"rms", 0.2}}));
  library.push_back(disturbance("step", nullptr));
  library.push_back(disturbance("impulse", nullptr));
  library.push_back(disturbance("state-dependent", {{"position_gain", 1.0}}));
  Vector q = Eigen::Vector2d(0.2, 0.4), dq = Eigen::Vector2d(1.0, -1.0),
         tau = Eigen::Vector2d(1, 2);
  Vector ddq(2), d(2);
  plant.forward_dynamics(0.0, q, dq, tau, ddq);
  AllocationCounter counter;
  for (int k = 0; k < 200; ++k) {
    plant.forward_dynamics(0.0, q, dq, tau, ddq);
    for (const auto& item : library) item->evaluate(1e-2 * k, q, dq, d);
  }
  CHECK(counter.count() == 0);
}
