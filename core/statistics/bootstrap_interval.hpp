// A percentile bootstrap confidence interval for the median of a sample (docs/statistics.md):
// `resamples` samples of the same size are drawn with replacement, the median of each taken
// (numpy's default quantile rule, core/metrics/sample_statistics.hpp), and the interval is the
// (1 - level) / 2 and (1 + level) / 2 quantiles of those medians. The draws come from a
// SplitMix64 stream of `seed`, and an index is (draw * size) >> 64, so the same sample and seed
// give the same interval on every platform and standard library.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace ctrlbench {

inline constexpr std::size_t kDefaultBootstrapResamples = 10000;

struct BootstrapInterval {
  double low = 0.0;
  double high = 0.0;
};

/// \brief The interval for the median of `sample` (non-empty; infinite values are allowed and
/// sort last or first) at confidence `level` in (0, 1).
BootstrapInterval bootstrap_median_interval(const std::vector<double>& sample, double level,
                                            std::size_t resamples, std::uint64_t seed);

}  // namespace ctrlbench
