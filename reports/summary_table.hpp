// The short table printed after a run: one row per run with settling time per band, steady RMS
// error, peak torque and torque energy.
#pragma once

#include <iosfwd>

#include <nlohmann/json.hpp>

namespace ctrlbench {

/// Formats the runs of a report (schema ctrlbench.report) as a fixed-width text table; runs of a
/// sweep are left to print_aggregate_table.
void print_summary_table(const nlohmann::json& report, std::ostream& out);

/// One table per grouping of the report's "aggregates": runs, diverged, settled, and median /
/// p95 / max of the settling time, steady RMS error and peak torque, with the worst run's id.
void print_aggregate_table(const nlohmann::json& report, std::ostream& out);

/// Per controller with a declared bound in seconds: runs, violations, unsettled, worst ratio.
/// Prints nothing when no controller of the report declares one.
void print_bound_summary(const nlohmann::json& report, std::ostream& out);

}  // namespace ctrlbench
