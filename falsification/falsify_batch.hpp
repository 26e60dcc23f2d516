// A falsification as a batch (core/batch/): each job of the plan is a unit, run on local
// threads, in a shard of the jobs (--shard K/N, joined by --merge), or over MPI ranks (--mpi).
// A unit's result travels as a payload (the job's outcomes, numbers exact, and on MPI its
// history lines), so falsified.json has the same bytes from threads, shards or ranks. The
// outputs of a whole falsification: falsified.json, counterexamples.json when a requirement
// broke, and the web page (reports/web/falsify_page.hpp).
#pragma once

#include <atomic>
#include <cstddef>
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/batch/batch_shard.hpp"
#include "falsification/falsify_plan.hpp"

namespace ctrlbench {

struct FalsifyUnitOptions {
  const std::atomic<bool>* stop_requested = nullptr;
  const RecordedCases* recorded = nullptr;  ///< an interrupted falsification's cases
  const nlohmann::json* history_header = nullptr;
  /// Keep the unit's history lines in its result (an MPI rank sends them to rank 0).
  bool collect_history = false;
  /// Each case's signed history line as it ends, on the thread that runs the unit.
  std::function<void(const FalsifyJob& job, const FalsifyCase& c, const nlohmann::json& line)>
      on_case;
};

/// A unit's result: the job's outcomes, its history lines (collected), or the error that ended it.
struct FinishedFalsifyJob {
  FalsifyJobResult result;
  std::vector<nlohmann::json> history;
  std::string error;
};

/// \brief Runs job `job` of `plan` as one unit; an error is kept, not thrown.
FinishedFalsifyJob falsify_unit(const FalsifyPlan& plan, std::size_t job,
                                const FalsifyUnitOptions& options);

/// The outcomes of a job, every number exact, and back.
nlohmann::json falsify_job_result_json(const FalsifyJobResult& result);
FalsifyJobResult falsify_job_result_of_json(const nlohmann::json& json);

std::string falsify_unit_payload(const FinishedFalsifyJob& finished);
FinishedFalsifyJob falsify_unit_of_payload(const std::string& payload);

/// \brief falsified-K-of-N.json: the suite, the shard, the history header and the outcomes of
/// the shard's jobs (by job index), with its checksum.
nlohmann::json falsify_shard_document(const FalsifyPlan& plan, const BatchShard& shard,
                                      const std::map<std::size_t, FalsifyJobResult>& results);

/// What a whole falsification wrote.
struct FalsifyOutputs {
  nlohmann::json falsified;
  bool counterexamples = false;  ///< whether counterexamples.json was written
};

/// \brief Joins the finished shards of `plan` in `dir`: checks every falsified-K-of-N.json (its
/// checksum, that it is a shard of this plan), and writes the merged history.jsonl and the
/// outputs of write_falsify_outputs while the folder is locked. Returns every job's outcomes in
/// job order, in `results`. Throws InputError for a falsified.json there already (unless
/// `force`), a missing, foreign or edited shard.
FalsifyOutputs merge_falsify_shards(const FalsifyPlan& plan, const std::filesystem::path& dir,
                                    bool force, std::vector<FalsifyJobResult>& results);

/// \brief Writes falsified.json, counterexamples.json (removing an earlier one when nothing
/// broke) and index.html into `dir`, each atomically.
FalsifyOutputs write_falsify_outputs(const FalsifyPlan& plan,
                                     const std::vector<FalsifyJobResult>& results,
                                     const std::filesystem::path& dir);

}  // namespace ctrlbench
