// Box plots of one metric over the groups of a sweep, as a static SVG (it needs no script, and a
// box's tooltip gives its numbers): one row per group, the box from the first to the third
// quartile with the median, whiskers to the furthest values within 1.5 interquartile ranges
// (Tukey), each value beyond drawn as a dot. Quartiles interpolate linearly between order
// statistics (core/metrics/sample_statistics.hpp, definition 7).
#pragma once

#include <string>
#include <vector>

namespace ctrlbench {

struct BoxSummary {
  std::size_t count = 0;
  double q1 = 0.0, median = 0.0, q3 = 0.0;
  double low_whisker = 0.0, high_whisker = 0.0;  ///< the extreme values within 1.5 IQR
  std::vector<double> outliers;                  ///< the values beyond the whiskers, ascending
};

/// The summary of a non-empty sample.
BoxSummary box_summary(std::vector<double> values);

struct BoxGroup {
  std::string label;
  std::vector<double> values;  ///< the runs' values of the metric
  std::string note;            ///< under the label, e.g. "12 unsettled"; "" for none
};

/// \param label  the metric with its unit, for the axis
std::string box_plot_svg(const std::string& title, const std::string& label,
                         const std::vector<BoxGroup>& groups, const std::string& alt);

}  // namespace ctrlbench
