// The page's figures of a sweep's distributions (reports/figures/sweep_distributions.hpp): per
// metric, the box plots and the distribution chart, with their captions.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/metrics/metric_declarations.hpp"
#include "reports/figures/sweep_distributions.hpp"

namespace ctrlbench {

/// The figures of one grouping, as HTML: for each metric a box plot and a distribution chart.
/// `anchor` prefixes the figures' ids.
std::string sweep_distribution_figures(const nlohmann::json& grouping, const RunsById& runs,
                                       const std::vector<MetricColumn>& metrics,
                                       const std::string& anchor);

}  // namespace ctrlbench
