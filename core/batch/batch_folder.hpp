// A batch's output folder, claimed by one process. It is locked (core/files/output_lock.hpp)
// from before the check of earlier outputs to the end of the batch, so two processes can neither
// both pass the check nor mix their files. What an earlier command left there is replaced only
// when the user asks: an interrupted batch's journal (core/batch/batch_journal.hpp) holds work
// that --resume can keep.
#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/files/output_lock.hpp"

namespace ctrlbench {

/// What a batch command does with the outputs an earlier command left in its folder.
enum class EarlierOutputs {
  kRefuse,   ///< the default: they stop the command (exit 2) and stay as they are
  kReplace,  ///< --force: the batch starts again and replaces them
  kResume,   ///< --resume: the batch continues the journal, or starts if there is none
};

/// The folder's files, as one batch command writes them.
struct BatchFolderLayout {
  std::filesystem::path directory;
  /// "" for a whole batch; for a shard, its journal's stem ("results-2-of-8"), so that the shards
  /// of one batch may write into one folder at once.
  std::string lock_name;
  /// The journal the batch appends to: results.jsonl, history.jsonl, or a shard's; empty for a
  /// command that only joins finished journals (a merge).
  std::filesystem::path journal;
  /// What a finished batch writes besides its journal (report.json, tuned.json).
  std::vector<std::filesystem::path> outputs;
  /// The batch in messages: "run", "tuning".
  std::string batch;
  /// What the journal holds when it is that of an interrupted batch of these same items, as the
  /// refusal says it ("12 of the 41 runs of an interrupted run of this suite"); none when it is
  /// missing, complete, or of another batch. Unset: a journal is never an interrupted one.
  std::function<std::optional<std::string>()> interrupted;
};

class BatchFolder {
 public:
  /// \brief Creates and locks the folder, then checks what it holds against `mode`:
  /// - kRefuse: an interrupted journal is refused ("JOURNAL: holds ...; allowed: --resume to
  ///   continue it, --force to start again, or another --out"), and so are a journal or outputs
  ///   of an earlier batch ("DIR: holds the outputs of an earlier BATCH ...");
  /// - kResume: outputs without a journal to continue are refused;
  /// - kReplace: nothing is refused.
  ///
  /// Throws InputError (exit 2) for a refusal or a folder locked by another process, and
  /// std::runtime_error when the folder or its lock cannot be made.
  BatchFolder(const BatchFolderLayout& layout, EarlierOutputs mode);

  /// Whether the batch continues its journal: --resume, and the journal is there.
  bool resumes() const { return resumes_; }

 private:
  OutputFolderLock lock_;
  bool resumes_ = false;
};

}  // namespace ctrlbench
