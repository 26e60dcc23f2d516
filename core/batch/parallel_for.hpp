// Work items on several threads: each item is computed on its own, so a result does not depend
// on the job count or on the order the items finish in. The batch layer's local half; MPI ranks
// are the other (core/batch/mpi_ranks.hpp).
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace ctrlbench {

/// The number of hardware threads, at least 1.
unsigned hardware_jobs();

/// \brief compute(i) for i in [0, count) on `jobs` threads (1: the calling thread), each result
/// handed to sink(i, result) as it is ready, one sink call at a time. Workers take the next
/// unstarted index: runs differ in length, so a static split would leave a core idle. Once
/// `stop` is set no new index starts; those in flight finish. An exception from `sink` stops the
/// other workers and is rethrown here.
template <typename Result>
void for_each_parallel(std::size_t count, unsigned jobs,
                       const std::function<Result(std::size_t)>& compute,
                       const std::function<void(std::size_t, Result&&)>& sink,
                       const std::atomic<bool>* stop = nullptr) {
  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  std::exception_ptr failure;
  std::mutex sink_mutex;
  const auto stopping = [&] {
    return failed.load() || (stop != nullptr && stop->load(std::memory_order_relaxed));
  };
  const auto work = [&] {
    for (std::size_t i = next++; i < count && !stopping(); i = next++) {
      Result result = compute(i);
      const std::lock_guard<std::mutex> lock(sink_mutex);
      if (failed.load()) return;
      try {
        sink(i, std::move(result));
      } catch (...) {
        failure = std::current_exception();
        failed = true;
        return;
      }
    }
  };
  const auto threads = std::min<std::size_t>(std::max(1U, jobs), count);
  if (threads <= 1) {
    work();
  } else {
    std::vector<std::jthread> workers;
    workers.reserve(threads);
    for (std::size_t k = 0; k < threads; ++k) workers.emplace_back(work);
  }  // joins
  if (failure) std::rethrow_exception(failure);
}

}  // namespace ctrlbench
