// What a falsification found, as a table (falsified.json's jobs, one row each): the requirement,
// whether it broke, the replicates whose search found a violation, the worst case's margin,
// value and bound, whether the search or the random baseline found it, the random baseline's own
// count and worst margin, and the counterexample to replay. `ctrlbench falsify` writes it as
// DIR/falsified.md; the page shows it per section.
#pragma once

#include <nlohmann/json.hpp>

#include "reports/comparison_table.hpp"

namespace ctrlbench {

/// The table of one section of falsified.json.
ComparisonTable falsify_table(const nlohmann::json& section);

/// Every section's table in Markdown, each under its id.
std::string falsify_tables_markdown(const nlohmann::json& falsified);

}  // namespace ctrlbench
