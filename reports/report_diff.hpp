// Two reports compared run by run (paired by id): for each metric the old and new value and the
// relative change. A metric got worse when it moved by more than the relative tolerance the way
// its declaration calls worse (grew, for a metric better when lower; fell, for one better when
// higher: MetricColumn::direction), when a settled run no longer settles, when a finished run
// diverged, when a metric the old report has is missing from the new one, or when a run
// disappeared. That makes the comparison usable as a CI gate. Both reports are read by
// load_report first, so every metric is a number, null or absent.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/metrics/metric_columns.hpp"

namespace ctrlbench {

struct MetricChange {
  std::string run;
  std::string metric;
  std::string old_text, new_text;
  double relative_change = 0.0;  ///< (new - old) / |old|; 0 when either has no value
  bool worse = false;
  std::string verdict;  ///< "WORSE", "better", "within tolerance", "new"
};

struct ReportDiff {
  std::vector<MetricChange> changes;  ///< only what changed
  std::vector<std::string> only_in_old, only_in_new;
  int regressions = 0;
};

ReportDiff diff_reports(const nlohmann::json& old_report, const nlohmann::json& new_report,
                        const std::vector<MetricColumn>& metrics, double tolerance);

/// A Markdown table of the changes and a one-line verdict.
std::string render_diff(const ReportDiff& diff, double tolerance);

}  // namespace ctrlbench
