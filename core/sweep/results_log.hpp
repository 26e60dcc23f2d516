// The results file of a suite run (JSON Lines): a header line that identifies the suite, the
// build and the selection of runs, then one line per finished run, appended as the run finishes
// and fsync'ed before the next. A killed run loses at most the runs in flight; `--resume` reads the
// file back, skips what it holds and appends the rest; `ctrlbench merge` joins the files of
// shards. The report is built from these records, so a resumed, sharded or MPI run writes the same
// report as one uninterrupted process.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace ctrlbench {

inline constexpr const char* kResultsSchema = "ctrlbench.results";
inline constexpr int kResultsSchemaVersion = 1;

struct ResultsFile {
  nlohmann::json header;
  std::vector<nlohmann::json> records;  ///< {"index": suite position, "run": report entry}
  std::size_t complete_bytes = 0;       ///< length up to the last complete line
  bool torn_tail = false;               ///< a last line without its newline (a killed write)
};

/// \brief Reads a results file; a torn last line is dropped. Throws InputError naming the file
/// and line for anything else that is not a results file.
ResultsFile read_results_file(const std::filesystem::path& file);

/// \brief Throws InputError when `found` (read from `file`) is not the header of the same runs as
/// `expected`: another suite (run hash), another build or plugin set, or another selection of
/// runs (when `same_selection`).
void require_same_run(const nlohmann::json& expected, const nlohmann::json& found,
                      const std::filesystem::path& file, bool same_selection);

class ResultsLog {
 public:
  /// A new file holding `header` alone (written atomically, replacing any earlier file).
  static ResultsLog create(const std::filesystem::path& file, const nlohmann::json& header);
  /// The file as a previous run of the same command left it; a torn last line is cut off.
  static ResultsLog resume(const std::filesystem::path& file, const nlohmann::json& header);

  ResultsLog(ResultsLog&& other) noexcept;
  ResultsLog& operator=(ResultsLog&&) = delete;
  ResultsLog(const ResultsLog&) = delete;
  ~ResultsLog();

  const std::filesystem::path& file() const { return file_; }
  /// The records already in the file when it was resumed.
  const std::vector<nlohmann::json>& previous_records() const { return previous_; }

  /// \brief Appends one record as one line, then fsync()s. Not thread-safe: callers serialise.
  void append(const nlohmann::json& record);

 private:
  ResultsLog(std::filesystem::path file, int descriptor, std::vector<nlohmann::json> previous);

  std::filesystem::path file_;
  int descriptor_ = -1;
  std::vector<nlohmann::json> previous_;
};

}  // namespace ctrlbench
