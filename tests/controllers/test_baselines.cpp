// The baseline controllers: each law against what its theory guarantees on the exact model
// (true = nominal, no disturbance), their parameter validation, and their building blocks.
#include <catch2/catch.hpp>

#include <cmath>

#include "controllers/predefined_time_smc.hpp"
#include "controllers/virtual_control.hpp"
#include "core/control/controller.hpp"
#include "core/error.hpp"
#include "core/execute/run_executor.hpp"
#include "core/suite/suite.hpp"
#include "plants/two_link_arm.hpp"

using namespace ctrlbench;

namespace {

/// One run of `controller` on the exact paper arm (true = nominal), no disturbance, continuous.
RunResult exact_model_run(const std::string& controller, const nlohmann::json& params,
                          double horizon = 10.0) {
  nlohmann::json run = {
      {"id", "r"},
      {"plant", {{"true", {{"m1", 1.5}, {"m2", 0.5}}}, {"nominal", {{"m1", 1.5}, {"m2", 0.5}}}}},
      {"controller", {{"type", controller}, {"params", params}}},
      {"initial_state", {{"q", {1.0, 1.0}}, {"dq", {0.1, 0.1}}}},
      {"horizon", horizon}};
  const Suite suite = parse_suite({{"runs", {run}}}, "inline.json");
  RunResult r = execute_run(suite.runs[0]);
  INFO(controller << ": " << r.error << r.outcome.reason);
  REQUIRE(r.status == RunStatus::kOk);
  return r;
}

double max_abs_error_after(const RunResult& r, double t0) {
  const auto e = r.log->error();
  double worst = 0.0;
  for (std::size_t k = 0; k < r.log->size(); ++k) {
    if (r.log->time()[k] >= t0)
      worst = std::max(worst, e.row(static_cast<Eigen::Index>(k)).cwiseAbs().maxCoeff());
  }
  return worst;
}

}  // namespace

TEST_CASE("computed torque on the exact model gives e'' + Kd e' + Kp e = 0", "[baselines]") {
  // Kp = 9, Kd = 6: critically damped at wn = 3, e(t) = (e0 + (de0 + 3 e0) t) exp(-3t).
  const RunResult r = exact_model_run("computed-torque", {{"kp", 9.0}, {"kd", 6.0}});
  const auto e = r.log->error();
  const double e0[2] = {1.0 - 0.2, 1.0 - 2.0};  // qd(0) = [0.2, 2.0]
  const double de0[2] = {0.1, 0.1};             // dqd(0) = 0
  double worst = 0.0;
  for (std::size_t k = 0; k < r.log->size(); ++k) {
    const double t = r.log->time()[k];
    for (int i = 0; i < 2; ++i) {
      const double exact = (e0[i] + (de0[i] + 3.0 * e0[i]) * t) * std::exp(-3.0 * t);
      worst = std::max(worst, std::abs(e(static_cast<Eigen::Index>(k), i) - exact));
    }
  }
  INFO("max deviation from the closed form " << worst);
  CHECK(worst < 1e-9);  // RK4 at 1e-4 s on a smooth closed loop
}

TEST_CASE("computed torque with integral action keeps the integral of e as its state",
          "[baselines]") {
  // Kd = 9, Kp = 27, Ki = 27 places all three poles at -3.
  const RunResult r = exact_model_run("computed-torque", {{"kp", 27.0}, {"kd", 9.0}, {"ki", 27.0}});
  const auto xi = r.log->controller_state();
  REQUIRE(xi.cols() == 2);
  // d(xi)/dt = e: the trapezoid integral of the logged e matches the logged state.
  const auto e = r.log->error();
  double integral = 0.0;
  for (std::size_t k = 1; k < r.log->size(); ++k) {
    const auto a = static_cast<Eigen::Index>(k - 1), b = static_cast<Eigen::Index>(k);
    integral += 0.5 * (r.log->time()[k] - r.log->time()[k - 1]) * (e(a, 0) + e(b, 0));
  }
  CHECK(xi(xi.rows() - 1, 0) == Approx(integral).margin(1e-6));
  CHECK(max_abs_error_after(r, 8.0) < 1e-4);
}

TEST_CASE("pd and pd-plus converge on the exact model", "[baselines]") {
  // Asymptotic laws: the error decays; the reference settles at 1.25 rad, where PD with exact
  // gravity compensation regulates to zero error (Takegaki-Arimoto), and PD+ tracks exactly.
  for (const char* name : {"pd", "pd-plus"}) {
    const RunResult r = exact_model_run(name, nullptr, 15.0);
    INFO(name);
    CHECK(max_abs_error_after(r, 14.0) < 1e-3);
    CHECK(max_abs_error_after(r, 14.0) < max_abs_error_after(r, 5.0));
  }
}

TEST_CASE("smc on the exact model stays within the boundary layer: |e| <= phi / lambda",
          "[baselines]") {
  const double phi = 0.02, lambda = 5.0;
  const RunResult r = exact_model_run("smc", {{"phi", phi}, {"lambda", lambda}});
  const auto s = r.log->signals();
  double worst_s = 0.0;
  for (std::size_t k = 0; k < r.log->size(); ++k) {
    if (r.log->time()[k] >= 6.0)
      worst_s = std::max(worst_s, s.row(static_cast<Eigen::Index>(k)).cwiseAbs().maxCoeff());
  }
  CHECK(worst_s <= phi);
  CHECK(max_abs_error_after(r, 6.0) <= phi / lambda);
}

TEST_CASE("ntsmc on the exact model reaches the surface and the band in finite time",
          "[baselines]") {
  const double phi = 0.02;
  const RunResult r = exact_model_run("ntsmc", nullptr);
  const auto s = r.log->signals();
  double worst_s = 0.0;
  for (std::size_t k = 0; k < r.log->size(); ++k) {
    if (r.log->time()[k] >= 5.0)
      worst_s = std::max(worst_s, s.row(static_cast<Eigen::Index>(k)).cwiseAbs().maxCoeff());
  }
  CHECK(worst_s <= phi);
  CHECK(max_abs_error_after(r, 5.0) < 0.01);
  CHECK(r.declared_bound.at("kind") == "depends-on-initial-state");
}

TEST_CASE("fixed-time, pt-smc and the APTBC variants settle within their declared bounds",
          "[baselines]") {
  for (const char* name : {"fixed-time", "pt-smc", "aptbc", "aptbc-nofuzzy", "aptbc-ff"}) {
    const RunResult r = exact_model_run(name, nullptr);
    INFO(name);
    const auto& check = r.metrics.at("bound_check");
    REQUIRE_FALSE(check.at("declared_bound").is_null());
    REQUIRE_FALSE(check.at("settling_time").is_null());
    CHECK(check.at("settling_time").get<double>() < check.at("declared_bound").get<double>());
    CHECK(check.at("respected").get<bool>());
  }
}

TEST_CASE("fixed-time: the declared bound is pi / (g sqrt(a b)) from the gains", "[baselines]") {
  const RunResult r =
      exact_model_run("fixed-time", {{"k1", 3.5}, {"h1", 4.0}, {"k2", 0.7}, {"h2", 0.6}}, 0.1);
  const double g = 5.0 / 13.0;
  const double a = std::pow(2.0, 1.0 - g / 2.0) * 3.5;
  const double b = 2.0 * std::pow(2.0, -g / 2.0) * 0.6;
  CHECK(r.declared_bound.at("seconds").get<double>() == Approx(M_PI / (g * std::sqrt(a * b))));
  // docs/controllers.md, `fixed-time`: k1 = h1 = 3.5, k2 = h2 = 0.7 give T_max = 2.98 s.
  const RunResult d = exact_model_run("fixed-time", nullptr, 0.1);
  CHECK(d.declared_bound.at("seconds").get<double>() == Approx(2.98).margin(0.005));
  CHECK(d.declared_bound.at("kind") == "fixed");
}

TEST_CASE("pt-smc: the patched surface is C1 and its slope is its derivative", "[baselines]") {
  PredefinedTimeSmcController c;
  const TwoLinkArm nominal(TwoLinkArmParameters::paper_nominal());
  c.configure(c.schema().resolve({{"eps", 1e-2}}, "", 2), nominal);
  const double eps = 1e-2, h = 1e-7;
  for (double e : {-0.5, -eps, -0.7 * eps, -1e-4, 0.0, 3e-4, 0.5 * eps, eps, 0.2}) {
    const double numeric = (c.surface(e + h) - c.surface(e - h)) / (2 * h);
    INFO("e = " << e);
    // At e = 0 the central difference of the sig^(1+g) term is c1 h^g, not its derivative 0.
    const double c1 = M_PI / (2 * 0.5 * 1.5);
    const double tolerance = e == 0.0 ? 2.0 * c1 * std::sqrt(h) : 1e-5 * std::abs(numeric);
    CHECK(std::abs(c.surface_slope(e) - numeric) <= tolerance);
  }
  // The patch's slope at 0 in closed form: c1 (1+g) eps^-g.
  CHECK(c.surface_slope(0.0) == Approx(M_PI / (2 * 0.5 * 1.5) * 1.5 / std::sqrt(eps)));
  // Continuous value and slope across |e| = eps.
  CHECK(c.surface(eps * (1 - 1e-12)) == Approx(c.surface(eps * (1 + 1e-12))).epsilon(1e-9));
  CHECK(c.surface_slope(eps * (1 - 1e-12)) ==
        Approx(c.surface_slope(eps * (1 + 1e-12))).epsilon(1e-6));
  CHECK(c.declared_bound().seconds.value() == Approx(3.0));
}

TEST_CASE("virtual control: alpha-dot equals the time derivative of alpha along e(t)",
          "[baselines]") {
  const VirtualControlGains g{3.5, 0.7, 0.5, 5.0 / 13.0, 1e-5};
  const double h = 1e-7;
  for (double e0 : {-0.8, -0.05, 0.01, 0.3, 2.0}) {
    for (double de : {-1.0, 0.4}) {
      const auto vc = virtual_control_with_rate(e0, de, g);
      const double numeric =
          (virtual_control(e0 + de * h, g) - virtual_control(e0 - de * h, g)) / (2 * h);
      INFO("e = " << e0 << ", de = " << de);
      CHECK(vc.alpha == virtual_control(e0, g));
      CHECK(vc.alpha_dot == Approx(numeric).epsilon(1e-5));
    }
  }
  const auto at_zero = virtual_control_with_rate(0.0, 0.7, g);
  CHECK(std::isfinite(at_zero.alpha_dot));
  CHECK(at_zero.alpha == 0.0);
}

TEST_CASE("baselines: out-of-range parameters are rejected with the range", "[baselines][errors]") {
  struct Case {
    const char* controller;
    nlohmann::json params;
    const char* fragment;
  };
  const std::vector<Case> cases = {
      {"pd", {{"kp", 0}}, "kp > 0"},
      {"pd-plus", {{"kd", -1}}, "kd > 0"},
      {"pd", {{"kp", {1, 2, 3}}}, "expected 2 numbers"},
      {"computed-torque", {{"ki", -1}}, "ki >= 0"},
      {"smc", {{"phi", 0}}, "phi > 0"},
      {"smc", {{"boundary_layer", "sign"}}, "allowed: sat, tanh"},
      {"ntsmc", {{"p", 4}}, "p = 4 must be odd"},
      {"ntsmc", {{"p", 7}, {"q", 3}}, "1 < p/q < 2"},
      {"ntsmc", {{"q", 2.5}}, "whole number"},
      {"fixed-time", {{"gamma", 1}}, "0 < gamma < 1"},
      {"fixed-time", {{"k1", 0}}, "k1 > 0"},
      {"pt-smc", {{"Tc1", 0}}, "Tc1 > 0"},
      {"pt-smc", {{"eps", -1e-3}}, "eps > 0"},
      {"aptbc-ff", {{"b", 0.5}}, "b > 1"},
      {"aptbc-nofuzzy", {{"kappa", 0}}, "kappa > 0"},
  };
  const TwoLinkArm nominal(TwoLinkArmParameters::paper_nominal());
  for (const auto& c : cases) {
    auto controller = ControllerRegistry::instance().create(c.controller);
    REQUIRE(controller);
    std::string message;
    try {
      controller->configure(controller->schema().resolve(c.params, "params", 2), nominal);
    } catch (const InputError& e) {
      message = e.what();
    }
    INFO(c.controller << " " << c.params.dump());
    CHECK_THAT(message, Catch::Contains(c.fragment));
  }
}

TEST_CASE("every registered controller configures with its defaults and clones",
          "[baselines][registry]") {
  const TwoLinkArm nominal(TwoLinkArmParameters::paper_nominal());
  for (const auto& name : ControllerRegistry::instance().names()) {
    auto c = ControllerRegistry::instance().create(name);
    c->configure(c->schema().resolve(nullptr, "", 2), nominal);
    const auto copy = c->clone();
    INFO(name);
    CHECK(copy->name() == name);
    CHECK(copy->state_size() == c->state_size());
    CHECK(c->state_names().size() == static_cast<std::size_t>(c->state_size()));
  }
  for (const char* name : {"pd", "pd-plus", "computed-torque", "smc", "ntsmc", "fixed-time",
                           "pt-smc", "aptbc", "aptbc-nofuzzy", "aptbc-ff"}) {
    CHECK(ControllerRegistry::instance().find(name) != nullptr);
  }
}
