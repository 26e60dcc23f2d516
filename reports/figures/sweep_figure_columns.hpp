// The metrics of a sweep's figures in `ctrlbench plot` when --metrics does not name them: the
// tables' default columns, and the metrics a tuned objective minimised for the runs' gains.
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

}  // namespace ctrlbench
