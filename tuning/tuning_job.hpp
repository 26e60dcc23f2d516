// One tuning job: a controller of a tuning section tuned on the section's training cases
// (tuning/tuner.hpp), then run with its tuned and with its default gains on the section's test
// cases. Its result is the controller's entry in tuned.json (tuning/tuned_document.hpp). Jobs
// are independent (each reseeds the optimizer), so `ctrlbench tune` may run them one after
// another, in shards (--shard) or over MPI ranks (--mpi) and get the same entries.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/suite/run_spec.hpp"
#include "tuning/tuner.hpp"
#include "tuning/tuning_definition.hpp"

namespace ctrlbench {

/// A front point's error bar on its test objective: the 95 % percentile bootstrap interval
/// over the test cases (docs/tuning.md, Fronts).
inline constexpr double kFrontIntervalLevel = 0.95;
inline constexpr std::size_t kFrontIntervalResamples = 2000;

/// A tuned value this close to an end of its range (a fraction of the range on the parameter's
/// scale) is flagged "at bound": the optimum may lie outside the range.
inline constexpr double kAtBoundFraction = 1e-3;

struct TuningJob {
  std::size_t section = 0;     ///< index into the suite's tuning sections
  std::size_t controller = 0;  ///< index into that section's controllers
  /// A warm-started point of a budget front: the job (an earlier one) whose optimum it starts
  /// from, the same controller at the tighter neighbouring bound.
  std::optional<std::size_t> warm_from;
  /// The unit of work it belongs to: a job alone, or with warm starts a controller's whole
  /// front, whose points must run in order. Shards and MPI ranks take whole units.
  std::size_t unit = 0;
};

/// \brief Every job of `sections`: section by section, each section's controllers in order.
/// Throws InputError when a warm-started front point is selected without the point it starts
/// from (`--sections`).
std::vector<TuningJob> tuning_jobs(const std::vector<TuningDefinition>& sections);

/// The jobs of each unit, in job order (which runs a front from its tightest bound).
std::vector<std::vector<std::size_t>> tuning_units(const std::vector<TuningJob>& jobs);

struct TuningJobResult {
  /// {"type", "free", "params", "feasible", "training", "evaluations", "training_runs",
  /// "stopped_by_wall_time", "convergence", "local_from_evaluation", "test": {"tuned",
  /// "untuned"}}, as docs/tuning.md describes.
  nlohmann::json entry;
  TuningOutcome outcome;
  double training_seconds = 0.0;  ///< wall time of the tuning on the training cases
  double test_seconds = 0.0;      ///< and of the test cases after it (not in the entry)
};

/// \brief Tunes controller `controller` of `section` on `training` and judges it on `test` (its
/// runs of the two sweeps, in case order), the test cases on `options.jobs` threads. Throws as
/// tune_controller does.
TuningJobResult run_tuning_job(const TuningDefinition& section, std::size_t controller,
                               const std::vector<const RunSpec*>& training,
                               const std::vector<const RunSpec*>& test,
                               const TunerOptions& options);

/// A candidate's numbers on `cases` cases as tuned.json records them: {"cases", "objective"
/// (null when a case failed), "budget": each declaration with its "value", "failed_cases",
/// "feasible"}.
nlohmann::json evaluation_json(const TuningDefinition& section,
                               const CandidateEvaluation& evaluation, std::size_t cases);

}  // namespace ctrlbench
