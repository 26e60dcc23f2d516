// The distributions of a sweep's metrics over the groups of one of its groupings (the report's
// "aggregates", e.g. by controller), for the web page and `ctrlbench plot` alike: per metric,
// each group's values as the tables read them (core/metrics/metric_columns.hpp), drawn as box
// plots (reports/figures/box_plot.hpp) and as the empirical distribution function of each group,
// F(x) = (runs with a value <= x) / (runs that finished). A settling time's F stops at the
// fraction of runs that settled: an unsettled run is never counted as a number.
#pragma once

#include <string>
#include <unordered_map>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/metrics/metric_declarations.hpp"
#include "reports/figures/box_plot.hpp"
#include "reports/figures/chart.hpp"

namespace ctrlbench {

/// The report's runs by id.
using RunsById = std::unordered_map<std::string, const nlohmann::json*>;
RunsById runs_by_id(const nlohmann::json& report);

struct MetricDistribution {
  std::string axis;             ///< the metric's label with its unit
  std::vector<BoxGroup> boxes;  ///< per group: its values, and its unsettled and failed runs
  Chart distribution;           ///< the empirical distribution function of each group
};

/// The distribution of `column` over the groups of `grouping` (one entry of "aggregates").
MetricDistribution metric_distribution(const nlohmann::json& grouping, const RunsById& runs,
                                       const MetricColumn& column);

/// The box plots of a distribution, titled by its metric.
std::string distribution_box_plot_svg(const MetricDistribution& distribution,
                                      const MetricColumn& column);

}  // namespace ctrlbench
