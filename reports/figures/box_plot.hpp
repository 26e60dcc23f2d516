// Box plots of one metric over the groups of a sweep, as a static SVG (it needs no script, and a
// box's tooltip gives its numbers): one row per group, drawn from its box summary
// (core/analysis/box_summary.hpp: quartiles, Tukey's whiskers, each value beyond as a dot).
#pragma once

#include <string>
#include <vector>

#include "core/analysis/box_summary.hpp"

namespace ctrlbench {

struct BoxGroup {
  std::string label;
  std::vector<double> values;  ///< the runs' values of the metric
  std::string note;            ///< under the label, e.g. "12 unsettled"; "" for none
};

/// \param label  the metric with its unit, for the axis
std::string box_plot_svg(const std::string& title, const std::string& label,
                         const std::vector<BoxGroup>& groups, const std::string& alt);

}  // namespace ctrlbench
