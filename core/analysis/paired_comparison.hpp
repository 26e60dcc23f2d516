// Paired statistics over common random numbers (docs/statistics.md): every controller of a sweep
// meets the same cases, so each controller is compared with a baseline case by case. A case is
// a sweep sample at a grid point, the controller axes aside (controller, controller.type); its
// runs are paired by controller type. Per other controller and metric: the median of the paired
// differences d = controller - baseline with its bootstrap interval, the Wilcoxon signed-rank
// test, the Holm-adjusted p-value over every comparison of the table, the wins, losses and ties,
// and the matched-pairs rank-biserial correlation. Runs that did not settle or did not finish
// are kept and ranked, never dropped: an unsettled settling time counts as the run's horizon
// (censored there, so it ranks behind every settled time), and a run that diverged, failed or
// timed out counts as +infinity on every metric (behind everything), so two such runs tie.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/metrics/metric_declarations.hpp"
#include "core/statistics/bootstrap_interval.hpp"
#include "core/statistics/wilcoxon_signed_rank.hpp"

namespace ctrlbench {

struct PairedComparisonOptions {
  std::string baseline;  ///< a controller type of the report
  std::vector<MetricColumn> metrics;
  double alpha = 0.05;  ///< a row is significant when its Holm-adjusted p-value is <= alpha
  double level = 0.95;  ///< of the bootstrap interval
  std::size_t resamples = kDefaultBootstrapResamples;
  std::uint64_t seed = 1;  ///< of the bootstrap's draws, the same for every row
};

/// One controller against the baseline on one metric.
struct PairedComparison {
  std::string controller;
  MetricColumn metric;
  std::size_t pairs = 0;            ///< cases both ran
  std::size_t censored = 0;         ///< of those, with an unsettled run (counted at its horizon)
  std::size_t failed = 0;           ///< with a run that did not finish (counted as +infinity)
  std::vector<double> differences;  ///< controller - baseline, in case order
  double median_difference = 0.0;
  BootstrapInterval interval;
  WilcoxonResult test;
  double holm_p = 1.0;
  std::size_t wins = 0, losses = 0, ties = 0;  ///< the controller better, worse, equal
  bool significant = false;
  /// Whether the controller is better than the baseline, by the metric's direction and the
  /// sign of the rank-biserial correlation (the test's own effect); read when significant.
  bool better = false;
  /// Why the row's numbers may mislead: the controller's or the baseline's tuned gains never
  /// met their budget on the training cases, or their replicates disagreed (the report's
  /// provenance "tuned"); empty: none.
  std::vector<std::string> warnings;
};

/// \brief Every other controller of `report` (a report JSON with sweeps) against the baseline,
/// per metric, controllers in report order. Throws InputError for a baseline the report does
/// not have, a report without paired cases (no sweep, or no case the baseline shares), a case
/// with two runs of one controller (a controller axis besides the type), or a metric a finished
/// run has no value of.
std::vector<PairedComparison> paired_comparisons(const nlohmann::json& report,
                                                 const PairedComparisonOptions& options);

/// What the report's provenance ("tuned", core/suite/suite.hpp) says against the tuned gains of
/// controller `type`: infeasible, not converged, at a bound of their range. Empty when its
/// gains were not tuned, or were tuned well.
std::vector<std::string> tuned_gain_problems(const nlohmann::json& report, const std::string& type);

}  // namespace ctrlbench
