// The distributions of a sweep's metrics over its groups (one grouping of the report's
// "aggregates", e.g. by controller): per metric, box plots (reports/web/box_plot.hpp) and the
// empirical distribution function of each group, F(x) = (runs with a value <= x) / (runs that
// finished). A settling time's F stops at the fraction of runs that settled: an unsettled run is
// never counted as a number.
#pragma once

#include <string>
#include <unordered_map>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/metrics/metric_declarations.hpp"

namespace ctrlbench {

/// The report's runs by id.
using RunsById = std::unordered_map<std::string, const nlohmann::json*>;
RunsById runs_by_id(const nlohmann::json& report);

/// The figures of one grouping, as HTML: for each metric a box plot and a distribution chart.
/// `anchor` prefixes the figures' ids.
std::string sweep_distribution_figures(const nlohmann::json& grouping, const RunsById& runs,
                                       const std::vector<MetricColumn>& metrics,
                                       const std::string& anchor);

}  // namespace ctrlbench
