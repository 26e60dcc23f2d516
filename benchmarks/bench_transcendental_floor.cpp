// The floor under an APTBC right-hand side on the two-link arm: its transcendental calls alone,
// through the same two-lane kernels (core/math/vector_math.hpp), in the same dependency order,
// with everything else reduced to the arithmetic that chains one evaluation to the next.
// Per right-hand side:
//   independent of the chain: sin and cos of q (the arms' terms; the true arm reuses them), the
//     log and exp of the estimate powers, one scalar exp of the reference and one of the fuzzy
//     basis, half a sine of the disturbance (RK4 repeats half of its stage times);
//   the chain: log, exp of sig(e), tanh of (15), then log, exp of sig(z).
// BM_Rhs_Aptbc_TwoLink less this is what the framework and the arithmetic of the law cost.
#include <benchmark/benchmark.h>

#include <cmath>

#include "core/math/vector_math.hpp"

namespace {

using namespace ctrlbench;

/// What an update and a right-hand side share: the nominal arm's sin and cos of q, the estimate
/// powers, and the chain of sig(e), (15) and sig(z). Their sum chains one evaluation to the next.
struct LawCalls {
  double value[2];
  double estimate_powers[2];
};

LawCalls law_calls(const double q[2], const double estimates[2]) {
  double s[2], c[2], e[2], lo[2], z[2], p[2];
  vector_math::sin_each(q, s, 2);
  vector_math::cos_each(q, c, 2);
  vector_math::log_each(estimates, p, 2);
  p[0] *= 1.38;
  p[1] *= 1.38;
  vector_math::exp_each(p, p, 2);
  for (int k = 0; k < 2; ++k) e[k] = std::abs(q[k] - 1.05);
  vector_math::log_each(e, lo, 2);
  for (double& v : lo) v *= 0.615;
  vector_math::exp_each(lo, lo, 2);
  for (int k = 0; k < 2; ++k) z[k] = 3.0 * lo[k];  // below 20: the kernel runs
  vector_math::tanh_each(z, z, 2);
  for (int k = 0; k < 2; ++k) z[k] = std::abs(z[k] * lo[k] + e[k]);
  vector_math::log_each(z, z, 2);
  for (double& v : z) v *= 0.615;
  vector_math::exp_each(z, z, 2);
  return {{z[0] + s[0] * c[0] + p[0], z[1] + s[1] * c[1] + p[1]}, {p[0], p[1]}};
}

void BM_TranscendentalFloor_AptbcRhs(benchmark::State& state) {
  double q[2] = {1.0, 1.1}, estimates[2] = {0.01, 0.02};
  double t = 0.0;
  long i = 0;
  for (auto _ : state) {
    const LawCalls law = law_calls(q, estimates);
    double d[2] = {0.0, 0.0};
    const double reference = std::exp(-t), fuzzy = std::exp(-0.3 * t);
    if ((i++ & 1) != 0) {
      const double wave[2] = {t, t};
      vector_math::sin_each(wave, d, 2);
    }
    for (int k = 0; k < 2; ++k) {
      q[k] += 1e-7 * (law.value[k] + d[k] + reference + fuzzy);
      estimates[k] += 1e-9 * law.estimate_powers[k];
    }
    t += 2.5e-5;
    benchmark::DoNotOptimize(q);
  }
}
BENCHMARK(BM_TranscendentalFloor_AptbcRhs);

// The same for one APTBC update (BM_ControlUpdate_TwoLink/aptbc): the calls of the law alone,
// without the true arm, the reference or the disturbance: law_calls and one scalar exp of the
// fuzzy basis.
void BM_TranscendentalFloor_AptbcUpdate(benchmark::State& state) {
  double q[2] = {1.0, 1.1}, estimates[2] = {0.01, 0.02};
  double t = 0.0;
  for (auto _ : state) {
    const LawCalls law = law_calls(q, estimates);
    const double fuzzy = std::exp(-0.3 * t);
    for (int k = 0; k < 2; ++k) {
      q[k] += 1e-7 * (law.value[k] + fuzzy);
      estimates[k] += 1e-9 * law.estimate_powers[k];
    }
    t += 2.5e-5;
    benchmark::DoNotOptimize(q);
  }
}
BENCHMARK(BM_TranscendentalFloor_AptbcUpdate);

}  // namespace
