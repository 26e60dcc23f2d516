// Statistics of a sample of one metric over runs: what sweep aggregates report and what a
// tuner's objective aggregates over its training cases.
//   mean:   (1/n) sum x_k;   std: sqrt(sum (x_k - mean)^2 / (n - 1)), NaN for n = 1;
//   quantile q: linear interpolation between the order statistics at rank q (n - 1), counted
//           from 0 (Hyndman and Fan's definition 7, numpy's default); median = quantile 0.5.
#pragma once

#include <cstddef>
#include <vector>

namespace ctrlbench {

struct SampleStatistics {
  std::size_t count = 0;
  double mean = 0.0;
  double deviation = 0.0;  ///< sample standard deviation (n - 1); NaN for one value
  double min = 0.0;
  double median = 0.0;
  double p95 = 0.0;
  double max = 0.0;
  std::size_t worst = 0;  ///< index of the largest value (the first one, if tied)
};

/// Quantile q in [0, 1] of sorted values by linear interpolation (definition 7).
double quantile_of_sorted(const std::vector<double>& sorted, double q);

/// The statistics of a non-empty sample.
SampleStatistics sample_statistics(const std::vector<double>& values);

}  // namespace ctrlbench
