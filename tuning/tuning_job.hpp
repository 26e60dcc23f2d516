// One tuning job: a controller of a tuning section tuned on the section's training cases
// (tuning/tuner.hpp), then run with its tuned and with its default gains on the section's test
// cases. Its result is the controller's entry in tuned.json (tuning/tuned_document.hpp). Jobs
// are independent (each reseeds the optimizer), so `ctrlbench tune` may run them one after
// another, in shards (--shard) or over MPI ranks (--mpi) and get the same entries.
#pragma once

#include <cstddef>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/io/run_spec.hpp"
#include "tuning/tuner.hpp"
#include "tuning/tuning_definition.hpp"

namespace ctrlbench {

struct TuningJob {
  std::size_t section = 0;     ///< index into the suite's tuning sections
  std::size_t controller = 0;  ///< index into that section's controllers
};

/// Every job of `sections`: section by section, each section's controllers in order.
std::vector<TuningJob> tuning_jobs(const std::vector<TuningDefinition>& sections);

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
