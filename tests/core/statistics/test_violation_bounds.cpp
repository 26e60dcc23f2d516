// The violation bounds against their closed forms and defining equations: the Clopper-Pearson
// upper limit p_u of v violations in n cases solves P(X <= v) = 1 - confidence for
// X ~ Binomial(n, p_u), which for v = 0 is 1 - (1 - c)^(1/n); the convex scenario epsilon of N
// cases and d variables solves sum_{i<d} C(N, i) e^i (1 - e)^(N - i) = beta, which for d = 1 is
// 1 - beta^(1/N). The tails are summed here term by term, not with the library that computes
// the bounds.
#include <catch2/catch.hpp>

#include <cmath>

#include "core/statistics/violation_bounds.hpp"

using namespace ctrlbench;

namespace {

/// P(X <= k) for X ~ Binomial(n, p), summed term by term in logs.
double binomial_lower_tail(int n, int k, double p) {
  double sum = 0.0;
  for (int i = 0; i <= k; ++i) {
    const double log_choose =
        std::lgamma(n + 1.0) - std::lgamma(i + 1.0) - std::lgamma(n - i + 1.0);
    sum += std::exp(log_choose + i * std::log(p) + (n - i) * std::log1p(-p));
  }
  return sum;
}

}  // namespace

TEST_CASE("violation bounds: Clopper-Pearson's upper limit solves its tail equation",
          "[statistics]") {
  // No violation in 200 held-out cases, at 95 %: 1 - 0.05^(1/200) = 1.487 %.
  CHECK(clopper_pearson_upper(200, 0, 0.95) ==
        Approx(1.0 - std::pow(0.05, 1.0 / 200)).epsilon(1e-12));
  CHECK(clopper_pearson_upper(200, 0, 0.95) == Approx(0.014867).margin(1e-6));
  for (const int n : {10, 50, 200}) {
    for (const int v : {1, 3, 7}) {
      for (const double confidence : {0.9, 0.95, 0.99}) {
        const double p = clopper_pearson_upper(n, v, confidence);
        CHECK(p > static_cast<double>(v) / n);
        CHECK(binomial_lower_tail(n, v, p) == Approx(1.0 - confidence).epsilon(1e-9));
      }
    }
  }
  CHECK(clopper_pearson_upper(20, 20, 0.95) == 1.0);
  CHECK(clopper_pearson_upper(0, 0, 0.95) == 1.0);
}

TEST_CASE("violation bounds: the convex scenario epsilon solves Campi and Garatti's tail",
          "[statistics]") {
  // One variable: (1 - e)^N = beta.
  CHECK(convex_scenario_epsilon(10, 1, 0.95) == Approx(1.0 - std::pow(0.05, 0.1)).epsilon(1e-12));
  for (const int n : {10, 30, 100}) {
    for (const int d : {2, 3, 4}) {
      const double e = convex_scenario_epsilon(n, d, 0.95);
      CHECK(binomial_lower_tail(n, d - 1, e) == Approx(0.05).epsilon(1e-9));
    }
  }
  // More variables, weaker statement: epsilon grows with d and shrinks with N.
  CHECK(convex_scenario_epsilon(10, 3, 0.95) > convex_scenario_epsilon(10, 2, 0.95));
  CHECK(convex_scenario_epsilon(100, 3, 0.95) < convex_scenario_epsilon(10, 3, 0.95));
  CHECK(convex_scenario_epsilon(3, 4, 0.95) == 1.0);
}
