#include "core/execute/parallel_runs.hpp"

namespace ctrlbench {

std::vector<RunResult> execute_runs(const std::vector<const RunSpec*>& specs, unsigned jobs,
                                    const RunFinished& on_finished) {
  std::vector<RunResult> results(specs.size());
  for_each_parallel<RunResult>(
      specs.size(), jobs, [&](std::size_t i) { return execute_run(*specs[i]); },
      [&](std::size_t i, RunResult&& result) {
        results[i] = std::move(result);
        if (on_finished) on_finished(i, results[i]);
      });
  return results;
}

}  // namespace ctrlbench
