// Early stopping of a candidate's training runs. A run can end before its horizon once the rest
// of it cannot change what the tuner does with the candidate:
// - it has broken a budget: a metric that grows with time (a peak, an integral of a signal
//   >= 0; MetricColumnDeclaration::grows_with_time) is already above what the budget allows one
//   case, at_most for a max over the cases and N at_most for a mean over N cases;
// - it can no longer beat the incumbent, the best feasible objective so far: with every term of
//   the objective growing with time and aggregated by mean or max, this case alone already puts
//   the objective above the incumbent, sum_t w_t v_t / N (mean) or w_t v_t (max) > incumbent,
//   since the other cases add values >= 0.
// The watch checks the log so far at fixed sample counts, so where a run stops depends only on
// the run and the incumbent, never on timing or --jobs. What it saw at the stop are lower bounds
// of the whole run's values, and the candidate is scored with them (docs/tuning.md).
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "core/metrics/run_metrics.hpp"
#include "core/params/name_table.hpp"
#include "core/sim/run_watch.hpp"
#include "tuning/tuning_definition.hpp"

namespace ctrlbench {

enum class EarlyStopCause { kNone, kBudget, kIncumbent };
inline constexpr NameTable<EarlyStopCause, 3> kEarlyStopCauseNames{{
    {EarlyStopCause::kNone, "none"},
    {EarlyStopCause::kBudget, "budget"},
    {EarlyStopCause::kIncumbent, "incumbent"},
}};

/// How often the log is checked: at this many evenly spaced sample counts over the horizon.
inline constexpr std::size_t kEarlyStopChecksPerRun = 40;

class CaseWatch final : public RunWatch {
 public:
  /// \param cases the candidate's number of training cases (N)
  /// \param incumbent the best feasible objective before this candidate; nullopt: none yet
  /// \param expected_samples the samples of the run at its horizon
  CaseWatch(const TuningDefinition& definition, std::size_t cases, std::optional<double> incumbent,
            std::size_t expected_samples);

  void start(const MetricSettings& settings) override;
  std::optional<std::string> check(const TrajectoryLog& log) override;

  EarlyStopCause cause() const { return cause_; }
  /// At the stop, each objective term's and each budget's value on the samples the run reached
  /// (NaN for a metric that does not grow with time); empty before a stop.
  const std::vector<double>& objective_values() const { return objective_values_; }
  const std::vector<double>& budget_values() const { return budget_values_; }

 private:
  const TuningDefinition& definition_;
  double cases_;
  std::optional<double> incumbent_;
  std::size_t check_every_;
  MetricSettings settings_;
  EarlyStopCause cause_ = EarlyStopCause::kNone;
  std::vector<double> objective_values_, budget_values_;
};

/// Whether any run of `definition` can stop early: early stopping is on, and a budget, or every
/// objective term, grows with time and is aggregated by mean or max.
bool can_stop_early(const TuningDefinition& definition);

}  // namespace ctrlbench
