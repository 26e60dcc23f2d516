// The update timings `ctrlbench timing --report DIR` adds to a report (report.json "timing",
// core/timing/update_timing.hpp) as a table: one row per controller with its latency
// percentiles, CV, instructions, allocations and real-time verdict.
#pragma once

#include <nlohmann/json.hpp>

#include "reports/comparison_table.hpp"

namespace ctrlbench {

/// An empty table (no rows) when the report has no timings.
ComparisonTable build_timing_table(const nlohmann::json& report);

}  // namespace ctrlbench
