// Tunes one controller of a tuning definition (tuning/tuning_definition.hpp) on its training
// cases with NLopt: a global stage (ISRES, which takes the budget as inequality constraints)
// from the controller's default gains, then a local polish (COBYLA, constrained too) from the
// best point found. The free parameters are searched on the unit cube, each mapped to its
// bounds on its own scale (linear or log). A candidate is every training case run with its
// gains; the cases run on `jobs` threads and their results are combined in case order, so the
// result does not depend on `jobs`. NLopt's random numbers are reseeded per controller, so the
// same definition gives the same evaluations, and the same result, every time.
// docs/tuning.md describes the method.
#pragma once

#include <atomic>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/execute/run_executor.hpp"
#include "core/suite/run_spec.hpp"
#include "tuning/early_stop.hpp"
#include "tuning/tuning_definition.hpp"

namespace ctrlbench {

/// Stands in for the objective of a candidate that failed on a case (diverged, timed out or
/// was refused by the controller): such a candidate is infeasible by its failure constraint,
/// and this finite value keeps the optimizers' arithmetic finite.
inline constexpr double kFailedCandidateObjective = 1e10;

/// One candidate: its gains and what the training cases made of them.
struct CandidateEvaluation {
  long long index = 0;      ///< 0-based, per controller, in the order the optimizer asked
  long long replicate = 0;  ///< 0-based: the tuning from seed + replicate
  /// 0-based: the round of a counterexample-guided tuning ("robust"), 0 otherwise
  long long round = 0;
  /// "global", "local", or "final": the result evaluated again in full, when it was ranked by
  /// runs stopped early
  std::string stage;
  std::vector<double> values;  ///< the free parameters, in the definition's order
  double objective = 0.0;      ///< the weighted sum of the objective's terms
  std::vector<double> budget;  ///< each budget's aggregate over the cases (NaN: no case ran)
  long long failed_cases = 0;  ///< cases that diverged, timed out or were refused
  /// Cases ended early (tuning/early_stop.hpp): for breaking a budget, and for being unable to
  /// beat the best candidate so far. Their values are lower bounds of the whole runs'.
  long long stopped_by_budget = 0;
  long long stopped_by_incumbent = 0;
  bool feasible = false;  ///< no failed case and every budget holds (on what the cases reached)

  /// Every case ran to its horizon.
  bool complete() const { return stopped_by_budget == 0 && stopped_by_incumbent == 0; }

  /// How far it is from feasible: failed cases, plus each budget's relative excess.
  double violation(const TuningDefinition& definition) const;
  /// The ranking the tuner keeps its best by: feasible beats infeasible, then the lower
  /// objective; between infeasible ones, fewer failed cases, then the smaller violation.
  bool better_than(const CandidateEvaluation& other, const TuningDefinition& definition) const;
  nlohmann::json to_json() const;
  static CandidateEvaluation from_json(const nlohmann::json& record);
};

/// How one stage of the search ended (tuned.json "stages"): the global stage once; the local
/// stage after its last restart.
struct StageReport {
  std::string stage;      ///< "global" or "local"
  std::string algorithm;  ///< as the suite names it: "isres", "cobyla", ...
  long long evaluations = 0;
  long long restarts = 0;  ///< local stage: runs after the first, each from the best point
  /// "evaluations" (its budget spent), "converged" (restarts from the best point found nothing
  /// better down to the smallest first step), "step_tolerance", "value_tolerance", "round_off",
  /// "wall_time"
  std::string stopped;
  nlohmann::json to_json() const;
};

struct TuningOutcome {
  std::string type;
  CandidateEvaluation best;  ///< the best feasible candidate, or the least violating one
  nlohmann::json params;     ///< the controller's complete parameters with the best gains
  long long evaluations = 0;
  long long replayed = 0;              ///< evaluations taken from an earlier history (resume)
  long long training_runs = 0;         ///< evaluations times training cases
  long long stopped_by_budget = 0;     ///< of those runs, ended early for a broken budget
  long long stopped_by_incumbent = 0;  ///< and for being unable to beat the best so far
  bool stopped_by_wall_time = false;
  /// After each evaluation, the best feasible objective so far (null before the first one).
  std::vector<nlohmann::json> convergence;
  long long local_from_evaluation = 0;  ///< 1-based: the local stage's first; 0: none
  std::vector<StageReport> stages;
};

/// Called once per evaluation, in order, before the optimizer sees it.
using EvaluationRecorded = std::function<void(const CandidateEvaluation&)>;

struct TunerOptions {
  unsigned jobs = 1;
  /// Evaluations of an earlier, interrupted tuning of this controller, in order: the optimizer
  /// asks for the same candidates again, and these answer without running the cases.
  std::vector<CandidateEvaluation> replay;
  EvaluationRecorded on_evaluation;
  /// Where the search starts, the free parameters in the definition's order (clamped into
  /// their bounds): a front point's warm start. Empty: the controller's default gains.
  std::vector<double> start;
  const std::atomic<bool>* stop_requested = nullptr;
  long long replicate = 0;  ///< stamped on every evaluation (its seed is the section's + this)
  long long round = 0;      ///< stamped on every evaluation: the robust tuning's round
};

/// \brief Tunes controller `controller_index` of `definition` on `training` (its training runs,
/// in case order). Throws std::runtime_error when a replayed evaluation does not match the
/// candidate the optimizer asks for, or when stopped (the history keeps what was done).
TuningOutcome tune_controller(const TuningDefinition& definition, std::size_t controller_index,
                              const std::vector<const RunSpec*>& training,
                              const TunerOptions& options);

/// x in [0, 1] to the parameter's value: low + x (high - low), or low (high / low)^x on a log
/// scale; and back (clamped into the bounds).
double value_at(const FreeParameter& free, double x);
double unit_of(const FreeParameter& free, double value);

/// The training (or test) runs with `values` of the free parameters in their controller's
/// parameters.
std::vector<RunSpec> with_free_values(const ControllerTuning& tuning,
                                      const std::vector<const RunSpec*>& runs,
                                      const std::vector<double>& values);

/// The free parameters' values in `params` (a controller's resolved parameters).
std::vector<double> free_values_of(const ControllerTuning& tuning, const nlohmann::json& params);

/// A candidate's objective and budgets from the results of its cases, in case order. `stops`,
/// when given, holds each case's watch: a run it stopped counts with the values it saw.
CandidateEvaluation evaluate_results(
    const TuningDefinition& definition, const std::vector<RunSpec>& cases,
    const std::vector<RunResult>& results,
    const std::vector<std::unique_ptr<CaseWatch>>* stops = nullptr);

/// Each objective term's value per finished case, in case order: the numbers
/// evaluate_results aggregates (an unsettled settling time at the horizon plus the penalty).
std::vector<std::vector<double>> objective_case_values(const TuningDefinition& definition,
                                                       const std::vector<RunSpec>& cases,
                                                       const std::vector<RunResult>& results);

/// The objective of the cases `indices` (a resample of them) from objective_case_values.
double objective_of_cases(const TuningDefinition& definition,
                          const std::vector<std::vector<double>>& values,
                          const std::vector<std::size_t>& indices);

}  // namespace ctrlbench
