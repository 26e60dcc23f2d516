#include "core/statistics/bootstrap_interval.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/metrics/sample_statistics.hpp"

namespace ctrlbench {
namespace {

/// SplitMix64 (Steele, Lea and Flood 2014): a fixed, portable stream.
struct SplitMix64 {
  std::uint64_t state;
  std::uint64_t next() {
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
  }
};

/// The high 64 bits of a * b, from 32-bit halves: floor(a b / 2^64), an index in [0, b) for a
/// uniform a (Lemire's multiply-shift, without the rejection step; its bias is below n / 2^64).
std::uint64_t high_product(std::uint64_t a, std::uint64_t b) {
  const std::uint64_t a_low = a & 0xFFFFFFFFULL, a_high = a >> 32;
  const std::uint64_t b_low = b & 0xFFFFFFFFULL, b_high = b >> 32;
  const std::uint64_t low_low = a_low * b_low;
  const std::uint64_t middle = a_high * b_low + (low_low >> 32);
  const std::uint64_t middle2 = a_low * b_high + (middle & 0xFFFFFFFFULL);
  return a_high * b_high + (middle >> 32) + (middle2 >> 32);
}

/// The median of `values` (reordered): the middle order statistic, or the mean of the two
/// middle ones, as quantile_of_sorted(sorted, 0.5) gives it, in linear time.
double median_in_place(std::vector<double>& values) {
  const std::size_t n = values.size();
  const auto middle = values.begin() + static_cast<std::ptrdiff_t>(n / 2);
  std::nth_element(values.begin(), middle, values.end());
  if (n % 2 == 1) return *middle;
  const double below = *std::max_element(values.begin(), middle);
  // quantile_of_sorted's rules for infinite values: an infinity wins, -inf with +inf is NaN.
  if (below == *middle) return below;
  if (std::isinf(below) || std::isinf(*middle)) return below + *middle;
  return below + 0.5 * (*middle - below);
}

}  // namespace

BootstrapInterval bootstrap_interval(std::size_t size, const ResampleStatistic& statistic,
                                     double level, std::size_t resamples, std::uint64_t seed) {
  if (size == 0 || resamples == 0 || !(level > 0.0 && level < 1.0)) {
    throw std::invalid_argument("a bootstrap needs a sample, resamples and a level in (0, 1)");
  }
  SplitMix64 random{seed};
  std::vector<std::size_t> indices(size);
  std::vector<double> statistics(resamples);
  for (std::size_t r = 0; r < resamples; ++r) {
    for (auto& index : indices) index = static_cast<std::size_t>(high_product(random.next(), size));
    statistics[r] = statistic(indices);
  }
  std::sort(statistics.begin(), statistics.end());
  return {quantile_of_sorted(statistics, (1.0 - level) / 2.0),
          quantile_of_sorted(statistics, (1.0 + level) / 2.0)};
}

BootstrapInterval bootstrap_median_interval(const std::vector<double>& sample, double level,
                                            std::size_t resamples, std::uint64_t seed) {
  std::vector<double> resample(sample.size());
  return bootstrap_interval(
      sample.size(),
      [&](const std::vector<std::size_t>& indices) {
        for (std::size_t k = 0; k < indices.size(); ++k) resample[k] = sample[indices[k]];
        return median_in_place(resample);
      },
      level, resamples, seed);
}

}  // namespace ctrlbench
