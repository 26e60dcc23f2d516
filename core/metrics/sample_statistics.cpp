#include "core/metrics/sample_statistics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace ctrlbench {

double quantile_of_sorted(const std::vector<double>& sorted, double q) {
  const double rank = q * static_cast<double>(sorted.size() - 1);
  const auto below = static_cast<std::size_t>(std::floor(rank));
  const std::size_t above = std::min(below + 1, sorted.size() - 1);
  const double weight = rank - static_cast<double>(below);
  // Equal neighbours (two infinities among them) need no interpolation, which would give NaN;
  // between an infinity and a number the infinity wins (their sum is it), and between -inf and
  // +inf the quantile is undefined (NaN).
  if (weight == 0.0 || sorted[above] == sorted[below]) return sorted[below];
  if (std::isinf(sorted[below]) || std::isinf(sorted[above])) return sorted[below] + sorted[above];
  return sorted[below] + weight * (sorted[above] - sorted[below]);
}

SampleStatistics sample_statistics(const std::vector<double>& values) {
  SampleStatistics s;
  s.count = values.size();
  const double n = static_cast<double>(values.size());
  s.mean = std::accumulate(values.begin(), values.end(), 0.0) / n;
  double squares = 0.0;
  for (const double x : values) squares += (x - s.mean) * (x - s.mean);
  s.deviation =
      values.size() > 1 ? std::sqrt(squares / (n - 1.0)) : std::numeric_limits<double>::quiet_NaN();
  std::vector<double> sorted = values;
  std::sort(sorted.begin(), sorted.end());
  s.min = sorted.front();
  s.max = sorted.back();
  s.median = quantile_of_sorted(sorted, 0.5);
  s.p95 = quantile_of_sorted(sorted, 0.95);
  s.worst =
      static_cast<std::size_t>(std::max_element(values.begin(), values.end()) - values.begin());
  return s;
}

}  // namespace ctrlbench
