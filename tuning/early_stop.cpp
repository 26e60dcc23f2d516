#include "tuning/early_stop.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

namespace ctrlbench {
namespace {

/// What one case's value may reach before the aggregate over `cases` cases must: the value of a
/// max, `cases` times the value of a mean; none for a p95 (some cases may exceed it).
std::optional<double> per_case_scale(CaseAggregate aggregate, double cases) {
  switch (aggregate) {
    case CaseAggregate::kMax:
      return 1.0;
    case CaseAggregate::kMean:
      return cases;
    case CaseAggregate::kP95:
      return std::nullopt;
  }
  return std::nullopt;
}

bool bounds_budget(const CaseMetric& budget) {
  return budget.column.grows_with_time && per_case_scale(budget.aggregate, 1.0).has_value();
}

bool bounds_objective(const TuningDefinition& definition) {
  return std::all_of(
      definition.objective.begin(), definition.objective.end(), [](const CaseMetric& term) {
        return term.column.grows_with_time && per_case_scale(term.aggregate, 1.0).has_value();
      });
}

double value_on(const CaseMetric& metric, const MetricInput& input) {
  if (!metric.column.grows_with_time) return std::numeric_limits<double>::quiet_NaN();
  const MetricValue value = metric.column.of(input);
  return value.kind == MetricValue::Kind::kValue ? value.value
                                                 : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace

bool can_stop_early(const TuningDefinition& definition) {
  return definition.early_stopping &&
         (bounds_objective(definition) ||
          std::any_of(definition.budget.begin(), definition.budget.end(), bounds_budget));
}

CaseWatch::CaseWatch(const TuningDefinition& definition, std::size_t cases,
                     std::optional<double> incumbent, std::size_t expected_samples)
    : definition_(definition),
      cases_(static_cast<double>(cases)),
      incumbent_(bounds_objective(definition) ? incumbent : std::nullopt),
      check_every_(std::max<std::size_t>(1, expected_samples / kEarlyStopChecksPerRun)) {}

void CaseWatch::start(const MetricSettings& settings) { settings_ = settings; }

std::optional<std::string> CaseWatch::check(const TrajectoryLog& log) {
  if (log.size() < 2 || (log.size() - 1) % check_every_ != 0) return std::nullopt;
  const MetricInput input(log, settings_);
  std::optional<std::string> reason;
  for (const CaseMetric& budget : definition_.budget) {
    if (!bounds_budget(budget)) continue;
    const double allowed = budget.at_most * *per_case_scale(budget.aggregate, cases_);
    const double value = value_on(budget, input);
    if (value > allowed) {
      cause_ = EarlyStopCause::kBudget;
      reason = fmt::format("{} = {:.6g} by t = {:.6g} s: over the {:.6g} one case may reach",
                           budget.column.name, value, log.time().back(), allowed);
      break;
    }
  }
  if (!reason && incumbent_) {
    double bound = 0.0;
    for (const CaseMetric& term : definition_.objective) {
      bound += term.weight * value_on(term, input) / *per_case_scale(term.aggregate, cases_);
    }
    if (bound > *incumbent_) {
      cause_ = EarlyStopCause::kIncumbent;
      reason = fmt::format(
          "by t = {:.6g} s this case puts the objective at {:.6g} or more, above "
          "the best so far, {:.6g}",
          log.time().back(), bound, *incumbent_);
    }
  }
  if (reason) {
    for (const CaseMetric& term : definition_.objective) {
      objective_values_.push_back(value_on(term, input));
    }
    for (const CaseMetric& budget : definition_.budget) {
      budget_values_.push_back(value_on(budget, input));
    }
  }
  return reason;
}

}  // namespace ctrlbench
