// A tuning as a batch: its plan read once from the suite (the sections and controllers chosen,
// each controller's training and test cases, the declarations every file names them by), its
// units (a job, or a controller's warm-started budget front, whose points run in order)
// computed here, on MPI ranks or in shards, and the documents made of their entries. The
// `ctrlbench tune` command and the Python module's tune() both stand on it; the command adds
// the options, the progress lines and the files of a folder (docs/tuning.md).
#pragma once

#include <atomic>
#include <cstddef>
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/run/run_api.hpp"
#include "tuning/tuned_file.hpp"
#include "tuning/tuning_definition.hpp"
#include "tuning/tuning_history.hpp"
#include "tuning/tuning_job.hpp"

namespace ctrlbench {

/// Which part of a suite's tuning to run: all of it by default.
struct TuningChoice {
  std::vector<std::string> sections;     ///< section or front ids; empty: all
  std::vector<std::string> controllers;  ///< controller types; empty: all
  int replicates = 0;                    ///< > 0: every section's replicates
  /// How the caller names the two lists in messages ("--sections" or "sections").
  std::string sections_option = "--sections";
  std::string controllers_option = "--controllers";
};

/// A job's name: (section id, controller type).
using TuningJobKey = std::pair<std::string, std::string>;

/// Not copyable: the cases point into its suite's runs (moving keeps them in place).
struct TuningPlan {
  TuningPlan() = default;
  TuningPlan(TuningPlan&&) = default;
  TuningPlan& operator=(TuningPlan&&) = default;
  TuningPlan(const TuningPlan&) = delete;
  TuningPlan& operator=(const TuningPlan&) = delete;
  ~TuningPlan() = default;

  Suite suite;
  std::vector<TuningDefinition> sections;
  std::vector<std::vector<std::vector<const RunSpec*>>> training;  ///< [section][controller]
  std::vector<std::vector<std::vector<const RunSpec*>>> test;
  std::vector<nlohmann::json> declarations;  ///< each section's, with its training hash
  std::vector<TuningJob> jobs;
  std::vector<std::vector<std::size_t>> units;  ///< the jobs of each unit (tuning_units)

  TuningJobKey key(const TuningJob& job) const;
  /// "section/type" when the plan has several sections, else "type".
  std::string job_name(const TuningJob& job) const;
};

/// \brief The suite in `file` read with its tuning sections, `choice` applied. Throws
/// InputError (with the file and line where known) for a suite without a "tuning" section, a
/// section that does not check, or a choice the suite does not have.
TuningPlan load_tuning_plan(const std::string& file, const SuiteOptions& options,
                            const TuningChoice& choice);

/// \brief The same for a suite already read (the Python module's).
TuningPlan tuning_plan_of(Suite suite, const TuningChoice& choice);

/// What a finished job of a unit sends back: its entry, its history lines (an MPI rank's; here
/// they go to the history as they are made) and its wall times, or the error that ended it.
struct FinishedTuningJob {
  nlohmann::json entry;
  std::vector<nlohmann::json> history;
  nlohmann::json seconds;  ///< {"training_seconds", "test_seconds"}
  std::string error;
};

/// A unit's payload as text, and back: how a unit's jobs cross an MPI rank.
std::string unit_payload(const std::vector<FinishedTuningJob>& jobs);
std::vector<FinishedTuningJob> unit_of_payload(const std::string& payload);

/// How a unit is tuned, and who hears of its progress.
struct TuningUnitOptions {
  unsigned jobs = 1;  ///< threads for each candidate's training cases
  const std::atomic<bool>* stop_requested = nullptr;
  /// Evaluations an interrupted tuning recorded (resume_history), replayed before new ones.
  const RecordedEvaluations* recorded = nullptr;
  /// The history's header: each evaluation's line is made for it (history_record).
  const nlohmann::json* history_header = nullptr;
  /// Keep each job's history lines in its FinishedTuningJob (an MPI rank sends them with the
  /// unit) rather than leave them to on_evaluation alone.
  bool collect_history = false;
  /// Each evaluation as it ends, with its history line (null without a header).
  std::function<void(const TuningJob&, const CandidateEvaluation&, const nlohmann::json& line)>
      on_evaluation;
  /// Each job as it ends.
  std::function<void(const TuningJob&, const TuningJobResult&)> on_job;
};

/// \brief The jobs of unit `unit`, in order, a warm-started point starting from the optimum of
/// the point before it. A job that throws ends the unit: its error is its last element.
std::vector<FinishedTuningJob> tune_unit(const TuningPlan& plan, std::size_t unit,
                                         const TuningUnitOptions& options);

/// What the finished units of a tuning gave, per job index: its entry and its wall times, and
/// the errors that ended units.
struct TuningResults {
  std::map<std::size_t, nlohmann::json> entries;
  std::map<std::size_t, nlohmann::json> seconds;  ///< {"training_seconds", "test_seconds"}
  std::vector<std::string> errors;

  /// \brief Adds the jobs of unit `unit` up to the first that failed, whose error it keeps.
  /// Returns false when one failed.
  bool add(const TuningPlan& plan, std::size_t unit,
           const std::vector<FinishedTuningJob>& finished);
};

/// \brief tuned.json of `entries` (per job index; a shard has only its own), sections in
/// order: tuned_document() of the plan.
nlohmann::json tuned_document_of(const TuningPlan& plan,
                                 const std::map<std::size_t, nlohmann::json>& entries);

/// \brief The whole tuning's tuned.json: every job's entry, and each section's replicate
/// ranking when it has replicates.
nlohmann::json whole_tuned_document(const TuningPlan& plan,
                                    const std::map<std::size_t, nlohmann::json>& entries);

/// \brief tuning-timing.json: per job in job order, {"section", "type", "training_seconds",
/// "test_seconds"}.
nlohmann::json tuning_timing(const TuningPlan& plan,
                             const std::map<std::size_t, nlohmann::json>& seconds);

/// \brief A whole tuning's files in `dir`, each written atomically: tuned.json,
/// tuning-timing.json, comparison.md, index.html and front-ID.svg of each budget front. Returns
/// the tuned.json as its readers see it (tuning/tuned_file.hpp).
TunedFile write_tuning_outputs(const std::filesystem::path& dir, const nlohmann::json& tuned,
                               const nlohmann::json& timing);

/// What `tune --merge` makes of the shards.
struct MergedTuning {
  nlohmann::json tuned;   ///< as whole_tuned_document
  nlohmann::json timing;  ///< as tuning_timing
};

/// \brief The shards' tuned-K-of-N.json and history-K-of-N.jsonl in `dir` joined: the
/// unsharded history.jsonl is written, and `write` gets the whole tuned.json and timing to write
/// the other outputs, while the folder is still locked. Throws InputError for a tuned.json
/// there already (unless `force`), a missing or unfinished shard, shards of two splits, a shard
/// of another tuning, or one edited after it was written (its checksum).
void merge_tuning_shards(const TuningPlan& plan, const std::filesystem::path& dir, bool force,
                         const std::function<void(const MergedTuning&)>& write);

}  // namespace ctrlbench
