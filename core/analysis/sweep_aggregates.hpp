// Aggregates of a sweep report: for each sweep and each grouping of its runs (the sweep's
// "group_by", by default its grid axes, and always the controller), every metric's count, mean,
// standard deviation, min, median, 95th percentile and max, with the run that gave the worst
// value. Runs that diverged or failed are counted apart and give no numbers; a settling time is
// aggregated over the runs that settled, beside the fraction that did. The statistics are those
// of core/metrics/sample_statistics.hpp (std is null for one run); worst is the largest value
// (every metric here is better when lower).
#pragma once

#include <vector>

#include <nlohmann/json.hpp>

#include "core/metrics/sample_statistics.hpp"

namespace ctrlbench {

/// The "aggregates" array of a report with sweeps; empty when it has none.
nlohmann::json sweep_aggregates(const nlohmann::json& report);

/// \brief The report of a suite run from its results header and run entries in suite order
/// (build_report), with the sweeps' aggregates when it has sweeps: what `ctrlbench run` writes
/// to report.json, `merge` after joining shards, and the Python module's run() returns.
nlohmann::json report_with_aggregates(const nlohmann::json& header,
                                      const std::vector<nlohmann::json>& entries);

}  // namespace ctrlbench
