#include "core/batch/batch_ranks.hpp"

#include <algorithm>

#include "core/batch/item_groups.hpp"
#include "core/batch/parallel_for.hpp"
#include "core/error.hpp"

namespace ctrlbench {

BatchRanks::BatchRanks(bool mpi) {
  if (!mpi) return;
  if (!mpi_built()) {
    throw InputError("", "--mpi",
                     "this ctrlbench was built without MPI; allowed: a build with MPI (install "
                     "libopenmpi-dev and openmpi-bin, as bash .ci/bootstrap does, and build "
                     "again)");
  }
  session_.emplace();
}

void BatchRanks::dispatch(const std::vector<std::size_t>& pending, unsigned jobs,
                          const RemoteCompute& compute, const PayloadSink& sink,
                          const std::atomic<bool>* stop, const std::string& batch_hash) const {
  if (session_) {
    mpi_coordinate(*session_, pending, compute, sink, stop, batch_hash);
    return;
  }
  for_each_parallel<std::string>(
      pending.size(), jobs, [&](std::size_t k) { return compute(pending[k]); },
      [&](std::size_t k, std::string&& payload) { sink(pending[k], std::move(payload)); }, stop);
}

void BatchRanks::dispatch_grouped(const std::vector<std::size_t>& pending,
                                  const std::vector<std::string>& keys, std::size_t group_size,
                                  unsigned jobs, const GroupCompute& compute_group,
                                  const PayloadSink& sink, const std::atomic<bool>* stop,
                                  const std::string& batch_hash) const {
  if (session_) {
    const RemoteCompute alone = [&](std::size_t index) {
      return std::move(compute_group({index}).front());
    };
    mpi_coordinate(*session_, pending, alone, sink, stop, batch_hash);
    return;
  }
  const std::vector<std::vector<std::size_t>> groups =
      group_consecutive(keys, group_size, std::max(1U, jobs));
  const auto items_of = [&](std::size_t g) {
    std::vector<std::size_t> items;
    for (const std::size_t position : groups[g]) items.push_back(pending[position]);
    return items;
  };
  for_each_parallel<std::vector<std::string>>(
      groups.size(), jobs, [&](std::size_t g) { return compute_group(items_of(g)); },
      [&](std::size_t g, std::vector<std::string>&& payloads) {
        for (std::size_t j = 0; j < groups[g].size(); ++j) {
          sink(pending[groups[g][j]], std::move(payloads[j]));
        }
      },
      stop);
}

void BatchRanks::serve(const RemoteCompute& compute, const std::string& batch_hash) const {
  mpi_serve(*session_, compute, batch_hash);
}

}  // namespace ctrlbench
