#include "core/sim/parallel_runs.hpp"

#include <algorithm>
#include <atomic>
#include <mutex>
#include <thread>

namespace ctrlbench {

unsigned hardware_jobs() { return std::max(1U, std::thread::hardware_concurrency()); }

std::vector<RunResult> execute_runs(const std::vector<const RunSpec*>& specs, unsigned jobs,
                                    const RunFinished& on_finished) {
  std::vector<RunResult> results(specs.size());
  std::atomic<std::size_t> next{0};
  std::mutex report_mutex;
  // Workers take the next unstarted run: runs differ in length, so a static split would leave a
  // core idle.
  const auto work = [&] {
    for (std::size_t i = next++; i < specs.size(); i = next++) {
      results[i] = execute_run(*specs[i]);
      if (on_finished) {
        const std::lock_guard<std::mutex> lock(report_mutex);
        on_finished(i, results[i]);
      }
    }
  };
  const auto threads = std::min<std::size_t>(std::max(1U, jobs), specs.size());
  if (threads <= 1) {
    work();
    return results;
  }
  std::vector<std::jthread> workers;
  workers.reserve(threads);
  for (std::size_t k = 0; k < threads; ++k) workers.emplace_back(work);
  workers.clear();  // joins
  return results;
}

}  // namespace ctrlbench
