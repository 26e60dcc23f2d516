// The results file of a suite run, a batch journal (core/batch/batch_journal.hpp): a header
// line that identifies the suite, the build and the selection of runs, then one line per finished
// run, appended as the run finishes and fsync'ed before the next. A record is {"index", "run",
// "run_hash", "sha256"}: the suite position, the report entry, the SHA-256 of the run's resolved
// spec (RunSpec::resolved_json), and the journal's checksum keyed with the suite's run hash, so a
// record edited by hand, or copied from the results of another suite, is refused with its line. A
// killed run loses at most the runs in flight; `--resume` reads the file back, skips what it holds
// and appends the rest; `ctrlbench merge` joins the files of shards. The report is built from these
// records, so a resumed, sharded or MPI run writes the same report as one uninterrupted process.
#pragma once

#include <cstddef>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/batch/batch_journal.hpp"

namespace ctrlbench {

inline constexpr const char* kResultsSchema = "ctrlbench.results";
inline constexpr int kResultsSchemaVersion = 2;  // 2: records carry run_hash and sha256

/// Expected run hash (results_run_hash of the resolved spec) of each selected run, by suite
/// position.
using RunHashes = std::map<std::size_t, std::string>;

/// SHA-256 of a run's resolved spec (RunSpec::resolved_json()), as a record carries it.
std::string results_run_hash(const nlohmann::json& resolved_run);

/// The checksum ("sha256") of a record: SHA-256 of the suite's run hash, a newline and the
/// record without its "sha256" member as compact JSON.
std::string results_record_checksum(const std::string& suite_run_hash,
                                    const nlohmann::json& record);

/// The results journal's format: its header shape and version, its records' shape.
const JournalFormat& results_journal_format();

/// A results file as read; each record is {"index": suite position, "run": report entry, ...}.
using ResultsFile = JournalText;

/// \brief Reads a results file; a torn last line is dropped. Throws InputError naming the file
/// and line for anything else that is not a results file: a header or record of the wrong shape
/// (core/report/report_shape.hpp), or a record whose checksum does not match.
ResultsFile read_results_file(const std::filesystem::path& file);

/// \brief read_results_file on text already read from `file`.
ResultsFile parse_results_text(const std::string& text, const std::string& file);

/// \brief Throws InputError "FILE:LINE: ..." for the first record of `results` (read from
/// `file`) that is not of a selected run (a key of `expected`) or whose run hash is not the
/// expected one: the record of another run under that index.
void require_expected_runs(const ResultsFile& results, const RunHashes& expected,
                           const std::filesystem::path& file);

/// \brief Throws InputError when `found` (read from `file`) is not the header of the same runs as
/// `expected`: another suite (run hash), another build or plugin set, or another selection of
/// runs (when `same_selection`).
void require_same_run(const nlohmann::json& expected, const nlohmann::json& found,
                      const std::filesystem::path& file, bool same_selection);

class ResultsLog {
 public:
  /// A new file holding `header` alone (written atomically, replacing any earlier file), for the
  /// runs `expected` names.
  static ResultsLog create(const std::filesystem::path& file, const nlohmann::json& header,
                           RunHashes expected);
  /// The file as a previous run of the same command left it; a torn last line is cut off. Its
  /// records must be of the runs `expected` names, with their hashes (require_expected_runs).
  static ResultsLog resume(const std::filesystem::path& file, const nlohmann::json& header,
                           RunHashes expected);

  ResultsLog(ResultsLog&& other) noexcept;
  ResultsLog& operator=(ResultsLog&&) = delete;
  ResultsLog(const ResultsLog&) = delete;
  ~ResultsLog();

  const std::filesystem::path& file() const { return file_; }
  /// The records already in the file when it was resumed.
  const std::vector<nlohmann::json>& previous_records() const { return previous_; }

  /// \brief Appends the record of the run at suite position `index` (one of the expected runs)
  /// as one line, then fsync()s. Not thread-safe: callers serialise.
  void append(std::size_t index, const nlohmann::json& entry);

  /// \brief Throws std::runtime_error unless the file written to is still under its name
  /// (JournalWriter::require_still_in_place).
  void require_still_in_place() const { journal_.require_still_in_place(); }

 private:
  ResultsLog(JournalWriter journal, std::vector<nlohmann::json> previous, RunHashes expected);

  std::filesystem::path file_;
  JournalWriter journal_;
  std::vector<nlohmann::json> previous_;
  RunHashes expected_;
};

}  // namespace ctrlbench
