#include "core/statistics/wilcoxon_signed_rank.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include <boost/math/distributions/normal.hpp>

namespace ctrlbench {
namespace {

/// counts[w] = the number of subsets of {1..n} whose sum is w, w = 0..n(n+1)/2: each subset is
/// one equally likely sign assignment under the null hypothesis.
std::vector<double> subset_sum_counts(std::size_t n) {
  const std::size_t total = n * (n + 1) / 2;
  std::vector<double> counts(total + 1, 0.0);
  counts[0] = 1.0;
  for (std::size_t rank = 1; rank <= n; ++rank) {
    for (std::size_t w = total; w >= rank; --w) counts[w] += counts[w - rank];
  }
  return counts;
}

}  // namespace

double wilcoxon_exact_cdf(std::size_t n, double w) {
  if (w < 0.0) return 0.0;
  const std::vector<double> counts = subset_sum_counts(n);
  const auto last = std::min(static_cast<std::size_t>(std::floor(w)), counts.size() - 1);
  double below = 0.0;
  for (std::size_t k = 0; k <= last; ++k) below += counts[k];
  return below / std::ldexp(1.0, static_cast<int>(n));
}

WilcoxonResult wilcoxon_signed_rank(const std::vector<double>& differences) {
  WilcoxonResult result;
  result.pairs = differences.size();
  std::vector<double> nonzero;
  for (const double d : differences) {
    if (d == 0.0 || std::isnan(d)) {
      ++result.zeros;
    } else {
      nonzero.push_back(d);
    }
  }
  const std::size_t n = nonzero.size();
  result.n = n;
  if (n == 0) return result;

  // Ranks of |d|, ties sharing the mean rank; the tie groups' sizes for the variance.
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return std::abs(nonzero[a]) < std::abs(nonzero[b]);
  });
  std::vector<double> rank(n);
  double tie_term = 0.0;  // sum over tie groups of t^3 - t
  bool ties = false;
  for (std::size_t first = 0; first < n;) {
    std::size_t last = first;
    while (last + 1 < n && std::abs(nonzero[order[last + 1]]) == std::abs(nonzero[order[first]])) {
      ++last;
    }
    const double mean_rank = 0.5 * static_cast<double>(first + last) + 1.0;
    for (std::size_t k = first; k <= last; ++k) rank[order[k]] = mean_rank;
    const auto t = static_cast<double>(last - first + 1);
    if (t > 1.0) {
      ties = true;
      tie_term += t * t * t - t;
    }
    first = last + 1;
  }
  for (std::size_t k = 0; k < n; ++k) {
    if (nonzero[k] > 0.0) result.w_plus += rank[k];
  }
  const double nn = static_cast<double>(n);
  result.w_minus = nn * (nn + 1.0) / 2.0 - result.w_plus;
  result.rank_biserial = (result.w_plus - result.w_minus) / (result.w_plus + result.w_minus);

  if (!ties && n <= kExactWilcoxonLimit) {
    result.exact = true;
    const double lower = wilcoxon_exact_cdf(n, result.w_plus);
    // P(W+ >= w) = P(W+ <= n(n+1)/2 - w) by the symmetry of the null distribution.
    const double upper = wilcoxon_exact_cdf(n, result.w_minus);
    result.p_value = std::min(1.0, 2.0 * std::min(lower, upper));
    return result;
  }
  const double mean = nn * (nn + 1.0) / 4.0;
  const double variance = nn * (nn + 1.0) * (2.0 * nn + 1.0) / 24.0 - tie_term / 48.0;
  if (!(variance > 0.0)) return result;  // every |d| tied and n = 1: nothing to test
  const double deviation = result.w_plus - mean;
  const double corrected = std::max(0.0, std::abs(deviation) - 0.5);
  result.z = std::copysign(corrected, deviation) / std::sqrt(variance);
  const boost::math::normal_distribution<double> standard;
  result.p_value =
      std::min(1.0, 2.0 * boost::math::cdf(boost::math::complement(standard, std::abs(result.z))));
  return result;
}

}  // namespace ctrlbench
