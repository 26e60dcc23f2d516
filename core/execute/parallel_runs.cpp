#include "core/execute/parallel_runs.hpp"

#include <algorithm>

namespace ctrlbench {

std::vector<RunResult> execute_runs(const std::vector<const RunSpec*>& specs, unsigned jobs,
                                    const RunFinished& on_finished,
                                    std::span<RunWatch* const> watches) {
  std::vector<RunResult> results(specs.size());
  const std::vector<std::vector<std::size_t>> groups = lockstep_groups(specs, std::max(1U, jobs));
  for_each_parallel<std::vector<RunResult>>(
      groups.size(), jobs,
      [&](std::size_t g) {
        std::vector<const RunSpec*> group;
        std::vector<RunWatch*> group_watches;
        for (const std::size_t i : groups[g]) {
          group.push_back(specs[i]);
          if (!watches.empty()) group_watches.push_back(watches[i]);
        }
        return execute_run_group(group, nullptr, group_watches);
      },
      [&](std::size_t g, std::vector<RunResult>&& group_results) {
        for (std::size_t j = 0; j < groups[g].size(); ++j) {
          const std::size_t i = groups[g][j];
          results[i] = std::move(group_results[j]);
          if (on_finished) on_finished(i, results[i]);
        }
      });
  return results;
}

}  // namespace ctrlbench
