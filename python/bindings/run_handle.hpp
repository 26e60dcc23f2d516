// A finished run as the Python module holds it: its spec, its result with the logged time
// series, and its report entry (the JSON of report.json's "runs" member). Python gets it
// through a shared pointer, and every array it hands out keeps the handle alive, so an array
// never outlives the memory it views.
#pragma once

#include <memory>
#include <string>

#include "core/run/file_output.hpp"
#include "core/run/run_api.hpp"

namespace ctrlbench::python {

struct RunHandle {
  RunSpec spec;
  RunResult result;
  nlohmann::json entry;  ///< run_entry(spec, result, false)
};

/// The handle of a run just executed: its report entry is written here, once.
std::shared_ptr<RunHandle> make_run_handle(const RunSpec& spec, RunResult&& result);

}  // namespace ctrlbench::python
