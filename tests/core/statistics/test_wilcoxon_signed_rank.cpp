// The Wilcoxon signed-rank test against a published worked example, against the null
// distribution enumerated here sign pattern by sign pattern, and against a case with zeros and
// ties worked by hand with the normal approximation's formulas (std::erfc, not Boost).
#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <vector>

#include "core/statistics/wilcoxon_signed_rank.hpp"

using namespace ctrlbench;

TEST_CASE("wilcoxon: the Hamilton depression scale example of Hollander and Wolfe",
          "[statistics]") {
  // Hollander and Wolfe, Nonparametric Statistical Methods (1973), p. 29: the depression scale
  // of 9 patients at the first (x) and second (y) visit after a tranquilizer. The published
  // statistic is T+ = 40; its exact upper tail is P(T+ >= 40) = 10 / 512 = 0.01953 (the subsets
  // of {1..9} with sum <= 5: {}, 1, 2, 3, 12, 4, 13, 5, 14, 23), so the two-sided p is 0.0390625.
  // R's wilcox.test(x, y, paired = TRUE) prints V = 40, p-value = 0.03906.
  const std::vector<double> x = {1.83, 0.50, 1.62, 2.48, 1.68, 1.88, 1.55, 3.06, 1.30};
  const std::vector<double> y = {0.878, 0.647, 0.598, 2.05, 1.06, 1.29, 1.06, 3.14, 1.29};
  std::vector<double> d;
  for (std::size_t k = 0; k < x.size(); ++k) d.push_back(x[k] - y[k]);
  const WilcoxonResult r = wilcoxon_signed_rank(d);
  CHECK(r.n == 9);
  CHECK(r.zeros == 0);
  CHECK(r.w_plus == 40.0);
  CHECK(r.w_minus == 5.0);
  CHECK(r.exact);
  CHECK(r.p_value == Approx(10.0 / 256.0).epsilon(1e-12));
  CHECK(r.rank_biserial == Approx(35.0 / 45.0).epsilon(1e-12));
}

TEST_CASE("wilcoxon: the exact p-value is the enumerated null distribution's, n = 1 to 12",
          "[statistics]") {
  std::mt19937_64 random(20261217);
  std::uniform_real_distribution<double> magnitude(0.1, 10.0);
  for (std::size_t n = 1; n <= 12; ++n) {
    // Untied magnitudes with random signs; the ranks are then 1..n.
    std::vector<double> d;
    for (std::size_t k = 0; k < n; ++k) {
      const double sign = (random() & 1U) != 0U ? 1.0 : -1.0;
      d.push_back(sign * (magnitude(random) + static_cast<double>(k) * 10.0));
    }
    double observed = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
      if (d[k] > 0.0) observed += static_cast<double>(k + 1);  // |d| increases with k
    }
    // Every sign pattern of the ranks is equally likely under the null: count those at least
    // as extreme, below and above.
    const std::size_t patterns = std::size_t{1} << n;
    double at_most = 0.0, at_least = 0.0;
    for (std::size_t mask = 0; mask < patterns; ++mask) {
      double w = 0.0;
      for (std::size_t k = 0; k < n; ++k) {
        if ((mask >> k) & 1U) w += static_cast<double>(k + 1);
      }
      at_most += w <= observed ? 1.0 : 0.0;
      at_least += w >= observed ? 1.0 : 0.0;
    }
    const double p =
        std::min(1.0, 2.0 * std::min(at_most, at_least) / static_cast<double>(patterns));
    const WilcoxonResult r = wilcoxon_signed_rank(d);
    INFO("n = " << n);
    CHECK(r.exact);
    CHECK(r.w_plus == observed);
    CHECK(r.p_value == Approx(p).epsilon(1e-12));
    CHECK(wilcoxon_exact_cdf(n, observed) == Approx(at_most / static_cast<double>(patterns)));
  }
}

TEST_CASE("wilcoxon: zeros are dropped and ties share their mean rank (normal approximation)",
          "[statistics]") {
  // d = 0, 0, 1, 1, -2, 3, 3, 3, -4, 5, 6, 7. Worked by hand: the two zeros are dropped, n = 10.
  // |d| ranks: 1, 1 -> 1.5 each; 2 -> 3; 3, 3, 3 -> 5 each; 4 -> 7; 5 -> 8; 6 -> 9; 7 -> 10.
  // W+ = 1.5 + 1.5 + 5 + 5 + 5 + 8 + 9 + 10 = 45, W- = 3 + 7 = 10.
  // Ties: E W+ = 10 * 11 / 4 = 27.5; Var W+ = 10 * 11 * 21 / 24 - ((2^3 - 2) + (3^3 - 3)) / 48
  // = 96.25 - 0.625 = 95.625; z = (45 - 27.5 - 0.5) / sqrt(95.625); p = erfc(z / sqrt 2).
  const std::vector<double> d = {0, 0, 1, 1, -2, 3, 3, 3, -4, 5, 6, 7};
  const WilcoxonResult r = wilcoxon_signed_rank(d);
  CHECK(r.pairs == 12);
  CHECK(r.zeros == 2);
  CHECK(r.n == 10);
  CHECK(r.w_plus == 45.0);
  CHECK(r.w_minus == 10.0);
  CHECK_FALSE(r.exact);
  const double z = 17.0 / std::sqrt(95.625);
  CHECK(r.z == Approx(z).epsilon(1e-12));
  CHECK(r.p_value == Approx(std::erfc(z / std::sqrt(2.0))).epsilon(1e-10));
  CHECK(r.p_value == Approx(0.0821).margin(5e-4));
  CHECK(r.rank_biserial == Approx(35.0 / 55.0).epsilon(1e-12));
  // All zeros: nothing to test.
  const WilcoxonResult none = wilcoxon_signed_rank({0.0, 0.0});
  CHECK(none.n == 0);
  CHECK(none.p_value == 1.0);
}

TEST_CASE("wilcoxon: a run that failed ranks above every finite difference", "[statistics]") {
  // +inf (the controller failed where the baseline did not) takes the largest rank; NaN (both
  // failed) counts as a zero.
  const WilcoxonResult r =
      wilcoxon_signed_rank({-1.0, 2.0, std::numeric_limits<double>::infinity(), std::nan("")});
  CHECK(r.zeros == 1);
  CHECK(r.n == 3);
  CHECK(r.w_plus == 2.0 + 3.0);
  CHECK(r.w_minus == 1.0);
}
