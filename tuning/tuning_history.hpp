// history.jsonl, the log of a tuning (docs/tuning.md, "history.jsonl"), a batch journal
// (core/batch/batch_journal.hpp): a header line naming the tuning (suite bytes, each section's
// declaration, the shard), then one line per evaluation as it ends, {"section", "controller",
// ...the evaluation, "sha256"}. The records are signed with the SHA-256 of the header, so an
// edited record, or one moved from another tuning, is refused. `ctrlbench
// tune --resume` replays the recorded evaluations of an interrupted tuning; `--merge` joins the
// histories of its shards into the one an unsharded tuning writes, job by job in the suite's order.
#pragma once

#include <cstddef>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/batch/batch_journal.hpp"
#include "core/batch/batch_shard.hpp"
#include "core/suite/suite.hpp"
#include "tuning/tuner.hpp"

namespace ctrlbench {

/// The version of the history's lines; 2 since records carry a checksum.
inline constexpr int kHistorySchemaVersion = 2;

/// The header line: {"schema_version", "suite", "suite_sha256", "sections": declarations,
/// "shard": [K, N] or null}.
nlohmann::json history_header(const Suite& suite, const std::vector<nlohmann::json>& declarations,
                              const std::optional<BatchShard>& shard);

/// An evaluation's line, with its checksum for the history whose header is `header`.
nlohmann::json history_record(const nlohmann::json& header, const std::string& section,
                              const std::string& controller, const CandidateEvaluation& evaluation);

/// The key the records of the history whose header is `header` are signed with: the SHA-256 of
/// the header as compact JSON.
std::string history_key(const nlohmann::json& header);

/// The checksum of `record` (without its "sha256" member) in the history whose header is
/// `header`.
std::string history_record_checksum(const nlohmann::json& header, const nlohmann::json& record);

/// Evaluations per (section id, controller type), each list in the order recorded.
using RecordedEvaluations =
    std::map<std::pair<std::string, std::string>, std::vector<CandidateEvaluation>>;

/// A history open for appending, and the evaluations it held.
struct ResumedHistory {
  JournalWriter journal;
  RecordedEvaluations recorded;
};

/// \brief The history of an interrupted tuning in `file`, whose header must be `header`,
/// continued: a last line cut short by a kill is cut off. Throws InputError naming the file and
/// line for another tuning's history (a history of another version is named as such), a line
/// that is not an evaluation, or a record that does not match its checksum.
ResumedHistory resume_history(const std::filesystem::path& file, const nlohmann::json& header);

/// \brief The lines of `shard_files` (histories of every shard of one tuning, each with the
/// header of its shard) as the unsharded history: `header`, then the lines of each job of
/// `jobs` (section id, controller type), in that order, each record's checksum checked against
/// its shard's header and made again for `header`. Throws InputError for a file with another
/// header, a torn line, an edited record, or a job no shard recorded.
std::vector<std::string> merged_history(
    const std::vector<std::filesystem::path>& shard_files,
    const std::vector<nlohmann::json>& shard_headers, const nlohmann::json& header,
    const std::vector<std::pair<std::string, std::string>>& jobs);

}  // namespace ctrlbench
