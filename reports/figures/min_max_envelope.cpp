#include "reports/figures/min_max_envelope.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ctrlbench {

Envelope min_max_envelope(const std::vector<SampledSeries>& series, double begin, double end,
                          std::size_t buckets) {
  buckets = std::max<std::size_t>(buckets, 1);
  const double width = end > begin ? (end - begin) / static_cast<double>(buckets) : 1.0;
  Envelope out;
  out.x.reserve(2 * buckets);
  for (std::size_t b = 0; b < buckets; ++b) {
    const double left = begin + static_cast<double>(b) * width;
    out.x.push_back(left + 0.25 * width);
    out.x.push_back(left + 0.75 * width);
  }
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  for (const SampledSeries& s : series) {
    std::vector<double> values(2 * buckets, kNaN);
    // Per bucket: the lowest and highest sample and where each came.
    std::vector<double> low(buckets, kNaN), high(buckets, kNaN);
    std::vector<std::size_t> low_at(buckets, 0), high_at(buckets, 0);
    const std::size_t n = std::min(s.t->size(), s.values->size());
    for (std::size_t i = 0; i < n; ++i) {
      const double t = (*s.t)[i];
      const double v = (*s.values)[i];
      if (!(t >= begin && t <= end) || !std::isfinite(v)) continue;
      const auto b = std::min(buckets - 1, static_cast<std::size_t>((t - begin) / width));
      if (std::isnan(low[b]) || v < low[b]) {
        low[b] = v;
        low_at[b] = i;
      }
      if (std::isnan(high[b]) || v > high[b]) {
        high[b] = v;
        high_at[b] = i;
      }
    }
    for (std::size_t b = 0; b < buckets; ++b) {
      const bool low_first = low_at[b] <= high_at[b];
      values[2 * b] = low_first ? low[b] : high[b];
      values[2 * b + 1] = low_first ? high[b] : low[b];
    }
    out.values.push_back(std::move(values));
  }
  return out;
}

}  // namespace ctrlbench
