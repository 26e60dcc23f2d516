// The numbers of a sweep's box plots (`ctrlbench plot`, SWEEP-boxplot.{png,svg}): per sweep its
// first grouping (the one its suite names), and per chosen metric and group the values of the
// runs, read by the metric's column as the tables read it (core/metrics/metric_declarations.hpp).
// The figure script only draws them: a metric is read in one place, so a figure and a table of
// the same report never disagree.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/metrics/metric_declarations.hpp"

namespace ctrlbench {

/// \brief The metrics a sweep's box plots show when `--metrics` does not say: the tables'
/// default columns, then the metrics of the objective the sweep's gains were tuned for (the
/// report's provenance.tuned: the sections that apply to `sweep`, or a file's one section),
/// each once.
std::vector<MetricColumn> sweep_figure_columns(const nlohmann::json& report,
                                               const std::string& sweep);

/// \brief Per sweep: {"sweep", "by", "groups": [label], "runs": [count per group],
/// "finished": [count per group], "panels": [{"name", "label", "unit", "settling",
/// "values": [[number per run with one] per group], "boxes": [box summary per group, null for
/// a group without values] (core/analysis/box_summary.hpp), "settled": [count per group]
/// (settling times)}]}. `columns` are the metrics of every sweep's panels; empty:
/// sweep_figure_columns of each. A value that is missing (a run that failed, a joint that never
/// settled) is left out, and counted by "finished" and "settled".
nlohmann::json sweep_figure_data(const nlohmann::json& report,
                                 const std::vector<MetricColumn>& columns);

}  // namespace ctrlbench
