// Runs of a suite on several threads. Each run builds its own plant, models, controller,
// reference and disturbance from its spec (execute_run), so nothing is shared between workers and
// a run's result does not depend on the job count or on the order the runs finish in.
#pragma once

#include <cstddef>
#include <functional>
#include <vector>

#include "core/sim/run_executor.hpp"

namespace ctrlbench {

/// Called once per finished run, in the order the runs finish, one call at a time.
using RunFinished = std::function<void(std::size_t index, const RunResult& result)>;

/// The number of hardware threads, at least 1.
unsigned hardware_jobs();

/// Executes every spec on `jobs` threads (1: on the calling thread) and returns the results in the
/// order of `specs`.
std::vector<RunResult> execute_runs(const std::vector<const RunSpec*>& specs, unsigned jobs,
                                    const RunFinished& on_finished = {});

}  // namespace ctrlbench
