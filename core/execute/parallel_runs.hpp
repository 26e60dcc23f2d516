// Runs of a suite on several threads. Each run builds its own plant, models, controller,
// reference and disturbance from its spec (execute_run), so nothing is shared between workers and
// a run's result does not depend on the job count or on the order the runs finish in.
#pragma once

#include <functional>
#include <span>
#include <vector>

#include "core/batch/parallel_for.hpp"
#include "core/execute/run_executor.hpp"

namespace ctrlbench {

/// Called once per finished run, in the order the runs finish, one call at a time.
using RunFinished = std::function<void(std::size_t index, const RunResult& result)>;

/// Executes every spec on `jobs` threads and returns the results in the order of `specs`.
/// `watches`, when not empty, holds each run's watch (see execute_run), in the order of `specs`.
std::vector<RunResult> execute_runs(const std::vector<const RunSpec*>& specs, unsigned jobs,
                                    const RunFinished& on_finished = {},
                                    std::span<RunWatch* const> watches = {});

}  // namespace ctrlbench
