// A comparison table built from a report: one row per run, one per controller with its runs
// aggregated (mean over the runs that settled or finished, worst case, and the fraction that
// settled), or one per group of a sweep's aggregates (mean, std, median, p95, max). The best value
// of each column is marked. Unsettled and diverged runs stay what they are: "unsettled" is never
// replaced by the horizon, and a diverged run has no metric values.
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/metrics/metric_columns.hpp"
#include "core/params/name_table.hpp"

namespace ctrlbench {

/// kGroups: one row per group of a sweep report's aggregates (core/analysis/sweep_aggregates.hpp).
enum class TableRows { kRuns, kControllers, kGroups };

/// The row kinds by the names `ctrlbench table --rows` takes (besides "auto").
inline constexpr NameTable<TableRows, 3> kTableRowsNames{{{TableRows::kRuns, "runs"},
                                                          {TableRows::kControllers, "controllers"},
                                                          {TableRows::kGroups, "groups"}}};

struct TableCell {
  std::string text;                                         ///< rounded for people
  double value = std::numeric_limits<double>::quiet_NaN();  ///< full precision; NaN when none
  bool best = false;
};

struct TableColumn {
  std::string label;
  std::string unit;  ///< "" for none
  bool numeric = true;
};

struct ComparisonTable {
  std::vector<TableColumn> columns;
  std::vector<std::vector<TableCell>> rows;
  /// Rows shown in bold (a significant difference); empty: none.
  std::vector<bool> marked_rows;
  /// Per row, a class its HTML row carries beside "marked" ("better", "worse"), so that a page
  /// tells a marked row's direction apart; empty: none.
  std::vector<std::string> row_classes;
  /// A note under the table (the method of a statistical table); empty: none. CSV has none.
  std::string legend;

  bool row_marked(std::size_t row) const { return row < marked_rows.size() && marked_rows[row]; }
};

ComparisonTable build_comparison_table(const nlohmann::json& report,
                                       const std::vector<MetricColumn>& metrics, TableRows rows);

/// The rows a table of `report` has when none are asked for ("auto"): groups for a report with
/// sweep aggregates, else controllers when it has runs of more than one, else runs.
TableRows automatic_table_rows(const nlohmann::json& report);

/// Marks the smallest (or, for `higher_is_better[c]`, the largest) numeric cell of each column
/// among the rows that contend: all of them when `contenders` is empty, else row r when
/// contenders[r].
void mark_best(ComparisonTable& table, const std::vector<bool>& higher_is_better,
               const std::vector<bool>& contenders = {});

/// Four significant digits, no exponent between 1e-3 and 1e5.
std::string round_for_table(double value);

/// A metric value as the tables show it: round_for_table, "unsettled" or "-" (missing).
std::string metric_value_text(const MetricValue& value);

}  // namespace ctrlbench
