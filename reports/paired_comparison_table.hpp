// The paired comparison of core/analysis/paired_comparison.hpp as a table: a row per
// controller and metric, the significant rows marked, with the legend that states the method
// (`ctrlbench compare`, `table --baseline`, the web page's comparison section).
#pragma once

#include <vector>

#include "core/analysis/paired_comparison.hpp"
#include "reports/comparison_table.hpp"

namespace ctrlbench {

/// The table: a row per comparison, the significant rows marked, with the legend that states
/// the method.
ComparisonTable paired_comparison_table(const std::vector<PairedComparison>& comparisons,
                                        const PairedComparisonOptions& options);

}  // namespace ctrlbench
