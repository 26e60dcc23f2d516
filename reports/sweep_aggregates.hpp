// Aggregates of a sweep report: for each sweep and each grouping of its runs (the sweep's
// "group_by", by default its grid axes, and always the controller), every metric's count, mean,
// standard deviation, min, median, 95th percentile and max, with the run that gave the worst
// value. Runs that diverged or failed are counted apart and give no numbers; a settling time is
// aggregated over the runs that settled, beside the fraction that did.
//   mean:   (1/n) sum x_k;   std: sqrt(sum (x_k - mean)^2 / (n - 1)), null for n = 1;
//   quantile q: linear interpolation between the order statistics at rank q (n - 1), counted
//           from 0 (Hyndman and Fan's definition 7, numpy's default); median = quantile 0.5.
//   worst:  the largest value (every metric here is better when lower).
#pragma once

#include <cstddef>
#include <vector>

#include <nlohmann/json.hpp>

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

/// The "aggregates" array of a report with sweeps; empty when it has none.
nlohmann::json sweep_aggregates(const nlohmann::json& report);

}  // namespace ctrlbench
