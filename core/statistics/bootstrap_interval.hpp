// Percentile bootstrap confidence intervals (docs/statistics.md): `resamples` samples of the
// same size are drawn with replacement, the statistic of each taken (for the median, numpy's
// default quantile rule, core/metrics/sample_statistics.hpp), and the interval is the
// (1 - level) / 2 and (1 + level) / 2 quantiles of those statistics. Used for the median of
// paired differences and for a tuned objective over its test cases. The draws come from a
// SplitMix64 stream of `seed`, and an index is (draw * size) >> 64, so the same sample and seed
// give the same interval on every platform and standard library.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

namespace ctrlbench {

inline constexpr std::size_t kDefaultBootstrapResamples = 10000;

struct BootstrapInterval {
  double low = 0.0;
  double high = 0.0;
};

/// A statistic of the resample that takes the items at `indices` (with repeats).
using ResampleStatistic = std::function<double(const std::vector<std::size_t>& indices)>;

/// \brief The percentile interval of `statistic` over `resamples` resamples of `size` items,
/// at confidence `level` in (0, 1).
BootstrapInterval bootstrap_interval(std::size_t size, const ResampleStatistic& statistic,
                                     double level, std::size_t resamples, std::uint64_t seed);

/// \brief The interval for the median of `sample` (non-empty; infinite values are allowed and
/// sort last or first) at confidence `level` in (0, 1).
BootstrapInterval bootstrap_median_interval(const std::vector<double>& sample, double level,
                                            std::size_t resamples, std::uint64_t seed);

}  // namespace ctrlbench
