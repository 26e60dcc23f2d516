// Metrics against the closed forms of docs/metrics.md, Self-checks.
#include <catch2/catch.hpp>

#include <cmath>

#include "core/metrics/run_metrics.hpp"
#include "core/metrics/signal_metrics.hpp"

using namespace ctrlbench;

namespace {

constexpr double kDt = 1e-3;
constexpr double kHorizon = 10.0;

/// A one-joint log with e(t) = error(t) (qd = 0) and u(t) = torque(t).
template <typename E, typename U>
TrajectoryLog synthetic_log(E error, U torque) {
  const auto samples = static_cast<std::size_t>(std::llround(kHorizon / kDt)) + 1;
  TrajectoryLog log(1, {}, {}, samples);
  ReferenceSample ref(1);
  Vector q(1), dq(1), u(1), none(0);
  for (std::size_t k = 0; k < samples; ++k) {
    const double t = static_cast<double>(k) * kDt;
    q[0] = error(t);
    dq[0] = 0.0;
    u[0] = torque(t);
    log.append(t, q, dq, ref, u, u, none, none);
  }
  return log;
}

std::vector<double> grid() {
  std::vector<double> t;
  for (int k = 0; k <= 10000; ++k) t.push_back(k * kDt);
  return t;
}

}  // namespace

TEST_CASE("metrics: e0 exp(-t) gives the closed-form settling time and integrals", "[metrics]") {
  const double e0 = 0.8;
  const TrajectoryLog log =
      synthetic_log([&](double t) { return e0 * std::exp(-t); }, [](double) { return 2.0; });
  MetricSettings settings;
  settings.settling_bands = {0.01, 0.001};
  settings.steady_window_start = 5.0;
  const nlohmann::json m = compute_run_metrics(log, settings);

  for (int b = 0; b < 2; ++b) {
    const auto& entry = m["settling_time"][b];
    const double band = entry["band"].get<double>();
    const double exact = std::log(e0 / band);
    const double measured = entry["per_joint"][0].get<double>();
    INFO("band " << band);
    // Last exit on a 1 ms grid: the first sample after the crossing.
    CHECK(measured >= exact);
    CHECK(measured < exact + kDt + 1e-12);
    CHECK(entry["max"].get<double>() == measured);
    CHECK(entry["norm_inf"].get<double>() == measured);
    CHECK(entry["settled"][0].get<bool>());
    CHECK(entry["rule"] == "last-exit");
  }
  const double T = kHorizon;
  // Trapezoid error on a smooth integrand is O(dt^2): 1e-6 relative is ample.
  CHECK(m["iae"].get<double>() == Approx(e0 * (1 - std::exp(-T))).epsilon(1e-6));
  CHECK(m["ise"].get<double>() == Approx(e0 * e0 * (1 - std::exp(-2 * T)) / 2).epsilon(1e-6));
  CHECK(m["itae"].get<double>() == Approx(e0 * (1 - (1 + T) * std::exp(-T))).epsilon(1e-6));
  CHECK(m["rms_error"]["per_joint"][0].get<double>() ==
        Approx(std::sqrt(e0 * e0 * (1 - std::exp(-2 * T)) / 2 / T)).epsilon(1e-6));
  const double steady_ise = e0 * e0 * (std::exp(-10.0) - std::exp(-20.0)) / 2.0;
  CHECK(m["rms_error_steady"]["per_joint"][0].get<double>() ==
        Approx(std::sqrt(steady_ise / 5.0)).epsilon(1e-5));
  CHECK(m["rms_error_steady"]["window"][0].get<double>() == Approx(5.0));
  CHECK(m["max_abs_error_steady"]["per_joint"][0].get<double>() ==
        Approx(e0 * std::exp(-5.0)).epsilon(1e-12));
  // Constant u: E = u^2 T, TV = 0.
  CHECK(m["torque_energy"]["total"].get<double>() == Approx(4.0 * T).epsilon(1e-12));
  CHECK(m["total_variation"]["total"].get<double>() == 0.0);
  CHECK(m["peak_torque"]["max"].get<double>() == 2.0);
  CHECK(m["rms_torque"]["per_joint"][0].get<double>() == Approx(2.0).epsilon(1e-12));
}

TEST_CASE("metrics: a signal that never enters the band is unsettled, never the horizon",
          "[metrics]") {
  const TrajectoryLog log =
      synthetic_log([](double t) { return 0.5 + 0.01 * t; }, [](double) { return 0.0; });
  MetricSettings settings;
  const nlohmann::json m = compute_run_metrics(log, settings);
  const auto& entry = m["settling_time"][0];
  CHECK(entry["per_joint"][0].is_null());
  CHECK(entry["max"].is_null());
  CHECK(entry["norm_inf"].is_null());
  CHECK_FALSE(entry["settled"][0].get<bool>());
}

TEST_CASE("metrics: enter, leave and re-enter gives the last exit", "[metrics]") {
  // Inside the band from 1 s, out again between 3 s and 4 s, inside after.
  const auto e = [](double t) {
    if (t < 1.0) return 1.0;
    if (t >= 3.0 && t < 4.0) return 0.5;
    return 0.0;
  };
  const auto t = grid();
  std::vector<double> x;
  x.reserve(t.size());
  for (double ti : t) x.push_back(e(ti));
  const auto ts = settling_time_last_exit(t, x, 0.01);
  REQUIRE(ts.has_value());
  // The last sample outside is the one just before t = 4 s.
  CHECK(*ts == Approx(4.0).margin(1e-9));
  // First entry would have said 1 s.
  CHECK(*ts > 3.5);
}

TEST_CASE("metrics: a signal always inside the band settles at the first sample", "[metrics]") {
  const auto t = grid();
  const std::vector<double> x(t.size(), 1e-4);
  const auto ts = settling_time_last_exit(t, x, 0.01);
  REQUIRE(ts.has_value());
  CHECK(*ts == 0.0);
}

TEST_CASE("metrics: total variation and energy of a square wave", "[metrics]") {
  // u = +1 / -1 switching every second: 9 switches of size 2, E = 1 * T.
  const TrajectoryLog log =
      synthetic_log([](double) { return 0.0; },
                    [](double t) { return (static_cast<int>(t + 1e-9) % 2) ? -1.0 : 1.0; });
  const nlohmann::json m = compute_run_metrics(log, MetricSettings{});
  CHECK(m["total_variation"]["total"].get<double>() == Approx(2.0 * 10).epsilon(1e-12));
  CHECK(m["total_variation"]["per_second"].get<double>() == Approx(2.0).epsilon(1e-12));
  // u^2 = 1 at every sample, so the energy is T whatever the switching.
  CHECK(m["torque_energy"]["total"].get<double>() == Approx(10.0).epsilon(1e-12));
}

TEST_CASE("metrics: trapezoid rule is exact for a linear integrand", "[metrics]") {
  const auto t = grid();
  std::vector<double> y;
  y.reserve(t.size());
  for (double ti : t) y.push_back(3.0 * ti + 1.0);
  CHECK(trapezoid(t, y) == Approx(1.5 * 100.0 + 10.0).epsilon(1e-13));
}

TEST_CASE("metrics: the bound check decides only what the horizon can tell", "[metrics][bounds]") {
  // e0 exp(-t) leaves the 0.01 band for the last time at ln(80) = 4.38 s; the horizon is 10 s.
  const double settles_at = std::log(0.8 / 0.01);
  const TrajectoryLog settling =
      synthetic_log([](double t) { return 0.8 * std::exp(-t); }, [](double) { return 0.0; });
  const TrajectoryLog never =
      synthetic_log([](double t) { return 0.5 + 0.01 * t; }, [](double) { return 0.0; });
  const auto check = [](const TrajectoryLog& log, double bound) {
    MetricSettings settings;
    settings.settling_bands = {0.01};
    settings.declared_bound = bound;
    return compute_run_metrics(log, settings).at("bound_check");
  };
  SECTION("settled within its bound: respected") {
    const auto c = check(settling, 8.0);
    CHECK(c.at("verdict") == "respected");
    CHECK(c.at("respected").get<bool>());
    CHECK(c.at("ratio").get<double>() == Approx(settles_at / 8.0).margin(kDt / 8.0));
  }
  SECTION("settled after its bound: a violation") {
    const auto c = check(settling, 3.0);
    CHECK(c.at("verdict") == "violated");
    CHECK_FALSE(c.at("respected").get<bool>());
  }
  SECTION("not settled by a horizon longer than its bound: unsettled, a violation") {
    const auto c = check(never, 5.0);
    CHECK(c.at("verdict") == "unsettled");
    CHECK_FALSE(c.at("respected").get<bool>());
    CHECK(c.at("ratio").is_null());
  }
  SECTION("not settled by a horizon equal to its bound: unsettled") {
    CHECK(check(never, kHorizon).at("verdict") == "unsettled");
  }
  SECTION("not settled by a horizon shorter than its bound: undecided, neither") {
    const auto c = check(never, 20.0);
    CHECK(c.at("verdict") == "undecided");
    CHECK(c.at("respected").is_null());
    CHECK(c.at("ratio").is_null());
  }
  SECTION("settled, with a horizon shorter than its bound: respected") {
    CHECK(check(settling, 20.0).at("verdict") == "respected");
  }
}
