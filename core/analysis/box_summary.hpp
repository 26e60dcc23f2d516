// The statistics of a box plot, defined once for every figure that draws one (the web page's
// SVG box plots and `ctrlbench plot`'s): the box from the first to the third quartile with the
// median, whiskers to the furthest values within 1.5 interquartile ranges of the box (Tukey),
// and each value beyond as an outlier. Quartiles interpolate linearly between order statistics
// (core/metrics/sample_statistics.hpp, definition 7 of Hyndman and Fan).
#pragma once

#include <cstddef>
#include <vector>

#include <nlohmann/json.hpp>

namespace ctrlbench {

struct BoxSummary {
  std::size_t count = 0;
  double q1 = 0.0, median = 0.0, q3 = 0.0;
  double low_whisker = 0.0, high_whisker = 0.0;  ///< the extreme values within 1.5 IQR
  std::vector<double> outliers;                  ///< the values beyond the whiskers, ascending

  /// {"count", "q1", "median", "q3", "low_whisker", "high_whisker", "outliers"}.
  nlohmann::json to_json() const;
};

/// The summary of a non-empty sample.
BoxSummary box_summary(std::vector<double> values);

}  // namespace ctrlbench
