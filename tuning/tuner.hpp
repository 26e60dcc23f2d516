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
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/io/run_spec.hpp"
#include "core/sim/run_executor.hpp"
#include "tuning/tuning_definition.hpp"

namespace ctrlbench {

/// Stands in for the objective of a candidate that failed on a case (diverged, timed out or
/// was refused by the controller): such a candidate is infeasible by its failure constraint,
/// and this finite value keeps the optimizers' arithmetic finite.
inline constexpr double kFailedCandidateObjective = 1e10;

/// One candidate: its gains and what the training cases made of them.
struct CandidateEvaluation {
  long long index = 0;         ///< 0-based, per controller, in the order the optimizer asked
  std::string stage;           ///< "global" or "local"
  std::vector<double> values;  ///< the free parameters, in the definition's order
  double objective = 0.0;      ///< the weighted sum of the objective's terms
  std::vector<double> budget;  ///< each budget's aggregate over the cases (NaN: no case ran)
  long long failed_cases = 0;  ///< cases that did not finish with status ok
  bool feasible = false;       ///< no failed case and every budget holds

  /// How far it is from feasible: failed cases, plus each budget's relative excess.
  double violation(const TuningDefinition& definition) const;
  nlohmann::json to_json() const;
  static CandidateEvaluation from_json(const nlohmann::json& record);
};

struct TuningOutcome {
  std::string type;
  CandidateEvaluation best;  ///< the best feasible candidate, or the least violating one
  nlohmann::json params;     ///< the controller's complete parameters with the best gains
  long long evaluations = 0;
  long long replayed = 0;  ///< evaluations taken from an earlier history (resume)
  bool stopped_by_wall_time = false;
  /// After each evaluation, the best feasible objective so far (null before the first one).
  std::vector<nlohmann::json> convergence;
};

/// Called once per evaluation, in order, before the optimizer sees it.
using EvaluationRecorded = std::function<void(const CandidateEvaluation&)>;

struct TunerOptions {
  unsigned jobs = 1;
  /// Evaluations of an earlier, interrupted tuning of this controller, in order: the optimizer
  /// asks for the same candidates again, and these answer without running the cases.
  std::vector<CandidateEvaluation> replay;
  EvaluationRecorded on_evaluation;
  const std::atomic<bool>* stop_requested = nullptr;
};

/// \brief Tunes controller `controller_index` of `definition` on `training` (its training runs,
/// in case order). Throws std::runtime_error when a replayed evaluation does not match the
/// candidate the optimizer asks for, or when stopped (the history keeps what was done).
TuningOutcome tune_controller(const TuningDefinition& definition, std::size_t controller_index,
                              const std::vector<const RunSpec*>& training,
                              const TunerOptions& options);

/// The training (or test) runs with `values` of the free parameters in their controller's
/// parameters.
std::vector<RunSpec> with_free_values(const ControllerTuning& tuning,
                                      const std::vector<const RunSpec*>& runs,
                                      const std::vector<double>& values);

/// The free parameters' values in `params` (a controller's resolved parameters).
std::vector<double> free_values_of(const ControllerTuning& tuning, const nlohmann::json& params);

/// A candidate's objective and budgets from the results of its cases, in case order.
CandidateEvaluation evaluate_results(const TuningDefinition& definition,
                                     const std::vector<RunSpec>& cases,
                                     const std::vector<RunResult>& results);

}  // namespace ctrlbench
