// The short table printed after a run: one row per run with its settling time per band and the
// other columns the metric declarations show by default (core/metrics/metric_declarations.cpp:
// today steady RMS error, peak torque and torque energy), each titled by its declaration.
#pragma once

#include <iosfwd>

#include <nlohmann/json.hpp>

namespace ctrlbench {

/// Formats the runs of a report (schema ctrlbench.report) as a fixed-width text table; runs of a
/// sweep are left to print_aggregate_table.
void print_summary_table(const nlohmann::json& report, std::ostream& out);

/// One table per grouping of the report's "aggregates": runs, stopped, settled, and median /
/// p95 / max of the settling time and of the other default columns the sweep aggregated, each
/// with the id of the run of its max.
void print_aggregate_table(const nlohmann::json& report, std::ostream& out);

/// Per controller with a declared bound in seconds: runs, violations, unsettled, worst ratio.
/// Prints nothing when no controller of the report declares one.
void print_bound_summary(const nlohmann::json& report, std::ostream& out);

}  // namespace ctrlbench
