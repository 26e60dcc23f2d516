// What a finished run hands to the process that records it: its report entry as one JSON line,
// then its CSV time series (nothing when the CSV is not kept). Threads and MPI ranks use the
// same text, so every way of running a suite records the same bytes.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/run/file_output.hpp"
#include "core/run/run_api.hpp"

namespace ctrlbench::cli {

std::string run_payload(const RunSpec& spec, const RunResult& result, bool write_csv);

/// The run hash (results_run_hash) of each run at the suite positions `indices`: what the
/// records of a results file for these runs must carry.
RunHashes selected_run_hashes(const Suite& suite, const std::vector<std::size_t>& indices);

struct FinishedRun {
  nlohmann::json entry;
  std::string payload;  ///< the whole payload; the CSV is its tail
  std::size_t csv_offset = 0;
  /// Empty: no CSV.
  std::string_view csv() const { return std::string_view(payload).substr(csv_offset); }
};

FinishedRun parse_run_payload(std::string&& payload);

}  // namespace ctrlbench::cli
