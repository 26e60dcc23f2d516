// The Wilcoxon signed-rank test of paired differences d_k = x_k - y_k against the null
// hypothesis that their distribution is symmetric about 0 (docs/statistics.md).
//   Zeros (d_k = 0) are dropped, as in Wilcoxon's original test and R's wilcox.test; their count
//   is reported. The n remaining |d_k| are ranked 1..n, ties getting the mean of their ranks
//   (an infinite |d_k|, a failed run, ranks above every finite one).
//   W+ = sum of the ranks of the d_k > 0, W- = n (n + 1) / 2 - W+.
//   Exact p-value (no tied |d_k| and n <= kExactWilcoxonLimit): the null distribution of W+ is
//   that of the rank sum of a uniformly random subset of {1..n}, counted by dynamic programming;
//   p = min(1, 2 min(P(W+ <= w), P(W+ >= w))).
//   Otherwise the normal approximation: E W+ = n (n + 1) / 4, Var W+ = n (n + 1) (2n + 1) / 24
//   - sum_ties (t^3 - t) / 48, z = (W+ - E W+ -+ 1/2) / sd with the continuity correction toward
//   the mean, p = 2 (1 - Phi(|z|)) by Boost.Math.
//   Effect size: the matched-pairs rank-biserial correlation r = (W+ - W-) / (W+ + W-) (Kerby
//   2014), in [-1, 1]; r > 0 when the positive differences dominate.
#pragma once

#include <cstddef>
#include <vector>

namespace ctrlbench {

/// Above this many non-zero differences the exact null distribution is not used: R's limit.
inline constexpr std::size_t kExactWilcoxonLimit = 50;

struct WilcoxonResult {
  std::size_t pairs = 0;  ///< differences given
  std::size_t zeros = 0;  ///< of those, exactly 0 (dropped)
  std::size_t n = 0;      ///< the non-zero ones, which are ranked
  double w_plus = 0.0;
  double w_minus = 0.0;
  bool exact = false;  ///< exact null distribution; else the normal approximation
  double z = 0.0;      ///< the normal approximation's statistic (0 when exact)
  double p_value = 1.0;
  double rank_biserial = 0.0;  ///< (W+ - W-) / (W+ + W-); 0 when n = 0
};

/// \brief The two-sided test of `differences` (NaN entries count as zeros: a pair where both
/// runs failed says nothing about which is better).
WilcoxonResult wilcoxon_signed_rank(const std::vector<double>& differences);

/// P(W+ <= w) for n non-zero, untied differences under the null hypothesis, exactly.
double wilcoxon_exact_cdf(std::size_t n, double w);

}  // namespace ctrlbench
