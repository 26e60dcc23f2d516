// What the held-out comparison reports of one controller on its test cases, besides the
// objective and the budget: each comparison column's statistics over the cases. The columns are
// the settling time at each of the runs' bands, steady RMS error, peak torque, torque energy
// and total variation (chattering); a settling time is summarised over the cases that settled,
// beside their count, as sweep aggregates do (docs/metrics.md, Aggregates).
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/execute/run_executor.hpp"
#include "core/suite/run_spec.hpp"

namespace ctrlbench {

/// The columns of the held-out table for runs with these settling bands.
std::vector<std::string> held_out_column_names(const std::vector<double>& settling_bands);

/// Per column, in the order given: {"metric" (the column's name), "label", "unit", "cases",
/// "settled" (settling times), "mean", "median", "max"}, over the results with status ok (null
/// statistics when none has a value).
nlohmann::json held_out_metrics(const std::vector<std::string>& columns,
                                const std::vector<RunResult>& results);

}  // namespace ctrlbench
