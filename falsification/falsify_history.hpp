// history.jsonl of a falsification, a batch journal (core/batch/batch_journal.hpp): a header line
// naming the falsification (the suite's bytes and runs, the tuned gains, its jobs, the shard),
// then one line per case as it ends, {"job", "replicate", "kind", "case", "sha256"}: the job's
// counterexample id, the replicate (from 0), "search" or "random", and the case with its check.
// Records are signed with the SHA-256 of the header, so an edited record, or one moved from
// another falsification, is refused. `ctrlbench falsify --resume` replays the cases of an
// interrupted falsification, so each search follows the same path to the same result;
// `--merge` joins the histories of its shards, job by job in the plan's order.
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/batch/batch_journal.hpp"
#include "core/batch/batch_shard.hpp"
#include "falsification/falsify_plan.hpp"

namespace ctrlbench {

inline constexpr int kFalsifyHistorySchemaVersion = 1;

/// The header line: {"schema", "schema_version", "suite", "suite_sha256", "run_hash", "tuned",
/// "jobs": the counterexample ids, "shard": [K, N] or null}.
nlohmann::json falsify_history_header(const FalsifyPlan& plan,
                                      const std::optional<BatchShard>& shard);

/// The key the records under `header` are signed with: the SHA-256 of the header, compact.
std::string falsify_history_key(const nlohmann::json& header);

/// A case's line, signed for the history whose header is `header`.
nlohmann::json falsify_history_record(const nlohmann::json& header, const FalsifySearchKey& search,
                                      const FalsifyCase& falsify_case);

struct ResumedFalsifyHistory {
  JournalWriter journal;
  RecordedCases recorded;
};

/// \brief The history of an interrupted falsification in `file`, whose header must be `header`,
/// continued (a torn last line is cut off). Throws InputError naming the file and line for
/// another falsification's history, a line that is not a case, or an edited record.
ResumedFalsifyHistory resume_falsify_history(const std::filesystem::path& file,
                                             const nlohmann::json& header);

/// \brief The unsharded history of `plan`: `header`, then the cases of each job in the plan's
/// order, from the finished shard histories `files` (shard k's header in `shard_headers`).
std::vector<std::string> merged_falsify_history(const FalsifyPlan& plan,
                                                const std::vector<std::filesystem::path>& files,
                                                const std::vector<nlohmann::json>& shard_headers,
                                                const nlohmann::json& header);

}  // namespace ctrlbench
