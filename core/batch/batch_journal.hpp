// A batch's journal (JSON Lines), the one format of results.jsonl and history.jsonl: a header
// line that names the batch, then one record per finished item, appended and fsync'ed as the
// item finishes (core/files/durable_append.hpp). Every record carries "sha256": the SHA-256 of
// the batch's key, a newline, and the record without "sha256" as compact JSON. The key is derived
// from the header (a suite's run hash, or the SHA-256 of the header itself), so a record edited
// by hand, or moved from the journal of another batch, is refused with its line.
//
// The torn-line rule: a last line without its newline is what a killed write leaves. A reader
// drops it; a writer that continues the journal cuts it off first, so the next record starts a
// line. Any other line that is not a record of the kind is an error naming the file and line.
#pragma once

#include <cstddef>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/files/durable_append.hpp"
#include "core/json/json_shape.hpp"

namespace ctrlbench {

/// SHA-256 of `key`, a newline and `record` without its "sha256" member as compact JSON.
std::string journal_record_checksum(const std::string& key, const nlohmann::json& record);

/// What one kind of journal is: its header check, its records' key and shape, and the words of
/// its messages.
struct JournalFormat {
  /// The kind's name in messages: "results file", "tuning history".
  std::string name;
  /// Throws InputError(file, path, detail, 1) for a first line that is not the header of this
  /// kind; `header` is null when the line is not JSON. Every check of the version goes here, so
  /// that a journal of another version is refused with a message that names it.
  std::function<void(const nlohmann::json& header, const std::string& file)> check_header;
  /// The key the records under `header` are signed with.
  std::function<std::string(const nlohmann::json& header)> record_key;
  /// The first problem of a record's shape, checked before its checksum; none when it is fine.
  std::function<std::optional<ShapeProblem>(const nlohmann::json& record)> check_record;
  /// Where a record whose checksum fails may come from ("the results of another suite").
  std::string foreign;
  /// What to do about such a record ("remove the line to run that run again").
  std::string advice;
};

/// A journal as read.
struct JournalText {
  nlohmann::json header;
  std::vector<nlohmann::json> records;    ///< every complete record, checked, in file order
  std::vector<std::size_t> record_lines;  ///< the line of each record in the file
  std::size_t complete_bytes = 0;         ///< length up to the last complete line
  bool torn_tail = false;                 ///< a last line without its newline (a killed write)
};

/// \brief The journal in `text` (read from `file`, which the messages name). Throws InputError
/// "FILE:LINE: PATH: problem" for an empty text, a header the format refuses, a line that is not
/// JSON, a record of the wrong shape, or a record that does not match its checksum.
JournalText parse_journal(const std::string& text, const std::string& file,
                          const JournalFormat& format);

/// \brief parse_journal of `file`, read as a regular file under the results files' size limit.
JournalText read_journal(const std::filesystem::path& file, const JournalFormat& format);

/// The journals of a batch's finished shards, to be joined into the journal of the whole.
struct ShardJournals {
  std::vector<std::filesystem::path> files;
  std::vector<JournalFormat> formats;  ///< each file's (its shard's header)
  /// The group a record belongs to (a job): the merged journal lists the groups in `order`.
  std::function<std::string(const nlohmann::json& record)> group;
  std::vector<std::string> order;
  /// What the message about a group no shard recorded says: "no shard's history has ...".
  std::function<std::string(const std::string& group)> missing;
};

/// \brief The lines of the whole batch's journal: `header`, then the records of every group of
/// `shards.order`, each group's in the order its shard wrote them, signed again with `key`.
/// Throws InputError for a file whose header its format refuses, a torn last line (a shard that
/// did not finish), an edited record, or a group no shard recorded.
std::vector<std::string> merged_shard_journals(const ShardJournals& shards,
                                               const nlohmann::json& header,
                                               const std::string& key);

/// Appends records to a journal, each on disk before append returns.
class JournalWriter {
 public:
  /// A new journal holding `header` alone, written atomically (replacing any earlier file),
  /// whose records are signed with `key`.
  static JournalWriter create(const std::filesystem::path& file, const nlohmann::json& header,
                              std::string key);
  /// The journal `previous` was read from, continued: a torn last line is cut off first.
  static JournalWriter reopen(const std::filesystem::path& file, const JournalText& previous,
                              std::string key);

  /// \brief Signs `record` (its "sha256") and appends it as one line, then fsync()s. Not
  /// thread-safe: callers serialise.
  void append(nlohmann::json record);
  /// \brief Appends a record signed already, for this journal's key (an MPI rank's record).
  void append_signed(const nlohmann::json& record);

  /// \brief Throws std::runtime_error unless the file written to is still under its name: the
  /// same file (device and inode) as the descriptor, with a link. A folder removed or replaced
  /// while the batch ran would otherwise leave the records in a file nobody reads.
  void require_still_in_place() const;

  const std::filesystem::path& file() const { return out_.file(); }
  const std::string& key() const { return key_; }

 private:
  JournalWriter(DurableAppendFile out, std::string key);

  DurableAppendFile out_;
  std::string key_;
};

}  // namespace ctrlbench
