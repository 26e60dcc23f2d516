#include "core/batch/batch_ranks.hpp"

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

void BatchRanks::serve(const RemoteCompute& compute, const std::string& batch_hash) const {
  mpi_serve(*session_, compute, batch_hash);
}

}  // namespace ctrlbench
