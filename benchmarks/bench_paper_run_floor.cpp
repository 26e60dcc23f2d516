// The floor under the 10 s paper run (BM_PaperRun_Continuous_10s): run ic-1.0 written by hand as
// one fixed-size function, as a specialised program would be, with the framework's own arithmetic
// and kernels (the arms' closed form, the fuzzy basis, the gains, the two-lane libmvec calls of
// core/math/vector_math.hpp) and none of its plumbing: no virtual call, no dynamic-size vector, no
// copy between controller, actuator, disturbance and plant, the reference and disturbance formed
// once per distinct stage time, and a log of q, dq and the torque at 1 ms into arrays sized once.
// It computes no metric and writes no file. The run's q(10) must agree with the framework's to
// 1e-9 rad, or the benchmark reports an error: it is the same closed loop.
//
// BM_PaperRun_Continuous_10s less this is what the framework's generality costs; this less
// BM_TranscendentalFloor_AptbcRhs times 400,000 right-hand sides is what the arithmetic costs.
// BM_PaperRunFloor_Metrics is the other part of a run that a hand-written program skips: the
// run's metrics from its 1 ms log (compute_run_metrics, as execute_run calls it).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "controllers/aptbc.hpp"
#include "controllers/fuzzy_basis.hpp"
#include "core/math/sig_powers.hpp"
#include "core/math/vector_math.hpp"
#include "core/metrics/run_metrics.hpp"
#include "paper_fixture.hpp"
#include "plants/two_link_arm.hpp"

namespace {

using namespace ctrlbench;

/// The reference and the disturbance at one time (both are functions of t alone).
struct TimeSample {
  double qd[2], dqd[2], ddqd[2], disturbance[2];
};

/// The paper's reference and its 100 Hz disturbance (scenarios/paper_reference.cpp, the
/// "paper" disturbance): exp(-t), exp(-4t) in one call, three sines in two.
TimeSample time_sample(double t) {
  TimeSample s{};
  const double exponents[2] = {-t, -4.0 * t};
  double e[2];
  vector_math::exp_each(exponents, e, 2);
  s.qd[0] = 1.25 - 1.4 * e[0] + 0.35 * e[1];
  s.qd[1] = 1.25 + e[0] - 0.25 * e[1];
  s.dqd[0] = 1.4 * e[0] - 1.4 * e[1];
  s.dqd[1] = -e[0] + e[1];
  s.ddqd[0] = -1.4 * e[0] + 5.6 * e[1];
  s.ddqd[1] = e[0] - 4.0 * e[1];
  double waves[3] = {200.0 * std::numbers::pi * t, t, 2.0 * t + std::numbers::pi / 2.0};
  vector_math::sin_each(waves, waves, 3);
  s.disturbance[0] = 0.5 * waves[0] + 0.2 * waves[1];
  s.disturbance[1] = 0.5 * waves[0] + 0.2 * waves[2];
  return s;
}

/// The closed loop of run ic-1.0 as one function of x = [q; dq; theta_hat; dl_hat].
class HandWrittenPaperLoop {
 public:
  HandWrittenPaperLoop() {
    AptbcParameters p = AptbcController::default_parameters();  // the suite's values
    p.kappa = 0.4;
    gamma_ = p.gamma;
    gains_ = derive_aptbc_gains(p, 2);
    lambda_ = p.lambda;
    inverse_two_tau2_ = 1.0 / (2.0 * p.tau * p.tau);
    inverse_varpi_ = 1.0 / p.varpi;
    fuzzy_.configure(p.fuzzy_centres, p.fuzzy_width, p.fuzzy_input_scale, 6);
  }

  /// dx at (t, x), with the torque the controller commands.
  void rhs(const TimeSample& s, const double x[6], double dx[6], double torque[2]) const {
    const double g = gamma_;
    double sines[2], cosines[2];
    vector_math::sin_each(x, sines, 2);
    vector_math::cos_each(x, cosines, 2);
    const double theta = std::max(x[4], 0.0), dl = std::max(x[5], 0.0);
    double powers[2] = {theta, dl};
    non_negative_powers(powers, 2, 1.0 + g, powers);

    double e[2], de[2], e_low[2], e_high[2], abar[2], alpha[2], z[2], z_low[2], z_high[2];
    for (int i = 0; i < 2; ++i) {
      e[i] = x[i] - s.qd[i];
      de[i] = x[2 + i] - s.dqd[i];
    }
    sig_pairs(e, 2, g, e_low, e_high);
    for (int i = 0; i < 2; ++i) {
      abar[i] = gains_.k1 * e_low[i] + gains_.k2 * e_high[i] + gains_.k3 * e[i];  // (16)
      alpha[i] = e[i] * abar[i] * inverse_varpi_;
    }
    vector_math::tanh_each(alpha, alpha, 2);
    for (int i = 0; i < 2; ++i) z[i] = de[i] + abar[i] * alpha[i];  // (15)
    const double basis_norm2 = fuzzy_.squared_norm(x[0] + x[1] + x[2] + x[3] + e[0] + e[1], 6);
    const double adaptive = (theta * basis_norm2 + dl) * inverse_two_tau2_;
    sig_pairs(z, 2, g, z_low, z_high);
    double a[2];
    for (int i = 0; i < 2; ++i) {  // (26)
      a[i] =
          s.ddqd[i] - gains_.h1 * z_low[i] - gains_.h2 * z_high[i] - (gains_.h3 + adaptive) * z[i];
    }
    const auto nominal =
        TwoLinkArm::terms(nominal_, sines[0], cosines[0], sines[1], cosines[1], x[2], x[3]);
    torque[0] = nominal.m11 * a[0] + nominal.m12 * a[1] + nominal.bias1;
    torque[1] = nominal.m12 * a[0] + nominal.m22 * a[1] + nominal.bias2;
    const double z_norm2 = z[0] * z[0] + z[1] * z[1];
    dx[4] = lambda_ * basis_norm2 * z_norm2 * inverse_two_tau2_ - gains_.m1 * x[4] -
            gains_.c1 * powers[0];                                                   // (27)
    dx[5] = z_norm2 * inverse_two_tau2_ - gains_.m2 * x[5] - gains_.c2 * powers[1];  // (28)
    const auto plant =
        TwoLinkArm::terms(true_, sines[0], cosines[0], sines[1], cosines[1], x[2], x[3]);
    dx[0] = x[2];
    dx[1] = x[3];
    TwoLinkArm::accelerations(plant, torque[0] + s.disturbance[0], torque[1] + s.disturbance[1],
                              dx[2], dx[3]);
  }

  /// Classical RK4 over `steps` steps of h from x, logging q, dq and the torque every
  /// `log_every` steps into `log` (7 values a sample, sized by the caller).
  void run(double x[6], long long steps, double h, long long log_every, double* log) const {
    double k1[6], k2[6], k3[6], k4[6], xs[6], torque[2];
    TimeSample begin = time_sample(0.0);
    for (long long k = 0; k < steps; ++k) {
      const double t = static_cast<double>(k) * h;
      const TimeSample middle = time_sample(t + 0.5 * h);
      const TimeSample end = time_sample(t + h);
      rhs(begin, x, k1, torque);
      if (k % log_every == 0) {
        double* row = log + 7 * (k / log_every);
        std::copy(x, x + 4, row);
        std::copy(torque, torque + 2, row + 4);
        row[6] = t;
      }
      for (int i = 0; i < 6; ++i) xs[i] = x[i] + 0.5 * h * k1[i];
      rhs(middle, xs, k2, torque);
      for (int i = 0; i < 6; ++i) xs[i] = x[i] + 0.5 * h * k2[i];
      rhs(middle, xs, k3, torque);
      for (int i = 0; i < 6; ++i) xs[i] = x[i] + h * k3[i];
      rhs(end, xs, k4, torque);
      for (int i = 0; i < 6; ++i) x[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
      begin = end;
    }
  }

 private:
  TwoLinkArm::Constants nominal_ = TwoLinkArm(TwoLinkArmParameters::paper_nominal()).constants();
  TwoLinkArm::Constants true_ = TwoLinkArm(TwoLinkArmParameters::paper_true()).constants();
  AptbcGains gains_{};
  FuzzyBasis fuzzy_;
  double gamma_ = 0.0, lambda_ = 0.0, inverse_two_tau2_ = 0.0, inverse_varpi_ = 0.0;
};

void BM_PaperRunFloor_HandWritten(benchmark::State& state) {
  const bench::PaperFixture fixture;
  const OdeState recorded_end = fixture.state_at(fixture.recorded.log->size() - 1);
  const HandWrittenPaperLoop loop;
  constexpr long long kSteps = 100000, kLogEvery = 10;
  std::vector<double> log(7 * (kSteps / kLogEvery + 1));
  double x[6] = {};
  for (auto _ : state) {
    const OdeState start = fixture.state_at(0);
    std::copy(start.begin(), start.end(), x);
    loop.run(x, kSteps, 1e-4, kLogEvery, log.data());
    benchmark::DoNotOptimize(log.data());
    benchmark::ClobberMemory();
  }
  const double deviation =
      std::max(std::abs(x[0] - recorded_end[0]), std::abs(x[1] - recorded_end[1]));
  state.counters["q10_deviation_rad"] = deviation;
  if (!(deviation <= 1e-9)) state.SkipWithError("q(10) differs from the framework's run");
}
BENCHMARK(BM_PaperRunFloor_HandWritten)->Unit(benchmark::kMillisecond);

void BM_PaperRunFloor_Metrics(benchmark::State& state) {
  const bench::PaperFixture fixture;
  MetricSettings settings;  // the suite's bands; the steady window from the declared 5 s bound
  settings.settling_bands = fixture.spec->settling_bands;
  settings.declared_bound = 5.0;
  settings.steady_window_start = 5.0;
  settings.steady_window_source = "declared bound";
  for (auto _ : state) {
    const nlohmann::json metrics = compute_run_metrics(*fixture.recorded.log, settings);
    benchmark::DoNotOptimize(&metrics);
  }
}
BENCHMARK(BM_PaperRunFloor_Metrics)->Unit(benchmark::kMillisecond);

}  // namespace
