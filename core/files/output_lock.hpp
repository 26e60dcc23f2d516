// One ctrlbench process per output folder. Two processes writing into the same folder would mix
// one suite's report with another's results and CSVs, and both would exit 0. Each command that
// writes into a folder (run, merge, report) holds an exclusive flock on DIR/.ctrlbench.lock for
// as long as it runs; the file holds the holder's PID, so the refused process can name it. The
// kernel drops the lock when the process ends, however it ends (SIGKILL included), so a stale
// lock file never blocks anyone. The file is left in place: removing it would let a third
// process lock a new file while a second still holds the old, unlinked one.
// The shards of one suite (--shard K/N) write distinct results files into one folder, and may run
// at the same time: each holds the folder lock shared and its own DIR/.ctrlbench.SHARD.lock
// exclusively, so shards exclude a whole run, a merge, a report and a second copy of themselves.
#pragma once

#include <filesystem>
#include <string>

namespace ctrlbench {

/// The lock file's name inside the output folder.
inline constexpr const char* kOutputLockName = ".ctrlbench.lock";

class OutputFolderLock {
 public:
  /// \brief Creates `directory` if it does not exist, then locks it. Throws InputError (exit 2)
  /// when another process holds it ("DIR is in use by ctrlbench process 1234"), when `directory`
  /// is a dangling symbolic link or not a directory, and std::runtime_error with the system's
  /// reason when the folder or the lock file cannot be created.
  /// `shard`: "" for a whole run, else a name of the shard ("results-2-of-8").
  explicit OutputFolderLock(const std::filesystem::path& directory, const std::string& shard = "");
  ~OutputFolderLock();
  OutputFolderLock(const OutputFolderLock&) = delete;
  OutputFolderLock& operator=(const OutputFolderLock&) = delete;

 private:
  int folder_descriptor_ = -1;
  int shard_descriptor_ = -1;
};

/// \brief Throws InputError unless `directory` is usable as an output folder: absent (it will be
/// created), a directory, or a symbolic link to one. A dangling symbolic link is named as such.
void require_output_folder(const std::filesystem::path& directory);

}  // namespace ctrlbench
