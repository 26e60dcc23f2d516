// Downsampling of time series for display that keeps every peak: the time span is cut into
// equal buckets and each series keeps, per bucket, its smallest and its largest sample, in the
// order they came (two points at a quarter and three quarters of the bucket). A peak one sample
// wide survives, which taking every k-th sample would lose. Series on different time grids come
// out on one shared grid, as uPlot wants its data.
#pragma once

#include <cstddef>
#include <vector>

namespace ctrlbench {

struct SampledSeries {
  const std::vector<double>* t = nullptr;       ///< sample times, non-decreasing
  const std::vector<double>* values = nullptr;  ///< one per time
};

struct Envelope {
  std::vector<double> x;                    ///< 2 per bucket
  std::vector<std::vector<double>> values;  ///< per series, one per x; NaN: no sample there
};

/// The envelope of `series` over [begin, end] in `buckets` buckets (at least 1). A sample at
/// `end` falls in the last bucket; samples outside [begin, end] are left out.
Envelope min_max_envelope(const std::vector<SampledSeries>& series, double begin, double end,
                          std::size_t buckets);

}  // namespace ctrlbench
