// What a finished run hands to the process that records it: its report entry as one JSON line,
// then its CSV time series (nothing when the CSV is not kept). Threads and MPI ranks use the
// same text, so every way of running a suite records the same bytes.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "core/io/suite.hpp"
#include "core/sim/run_executor.hpp"

namespace ctrlbench::cli {

std::string run_payload(const RunSpec& spec, const RunResult& result, bool write_csv);

struct FinishedRun {
  nlohmann::json entry;
  std::string csv;  ///< empty: no CSV
};

FinishedRun parse_run_payload(const std::string& payload);

}  // namespace ctrlbench::cli
