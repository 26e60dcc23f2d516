// A batch's items over MPI ranks (`mpirun -np P ctrlbench run SUITE --mpi`, or `tune --mpi`).
// Rank 0 coordinates: it hands out one item at a time to whichever rank asks (dynamic load
// balancing, since items differ in length), computes items itself on a second thread, and is the
// only rank that writes files. Every other rank loads the same input, computes the items it is
// given and sends back each item's payload (a run's report entry and CSV, a tuning unit's
// entries and history, as text). Only rank 0's main thread calls MPI (MPI_THREAD_FUNNELED).
// Commands reach it through BatchRanks (core/batch/batch_ranks.hpp).
//
// Built when CMake finds MPI (libopenmpi-dev); otherwise mpi_built() is false and --mpi is
// refused with a message.
#pragma once

#include <atomic>
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace ctrlbench {

bool mpi_built();

/// MPI_Init_thread on construction, MPI_Finalize on destruction.
class MpiSession {
 public:
  MpiSession();
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;

  int rank() const { return rank_; }
  int size() const { return size_; }

  /// \brief Every rank passes its verdict (0: ready); all get the largest. A rank that failed to
  /// load the suite thus stops the others before any run starts.
  int agree(int status) const;

 private:
  int rank_ = 0;
  int size_ = 1;
};

/// Computes the run at a suite index and returns its payload.
using RemoteCompute = std::function<std::string(std::size_t index)>;
/// Takes a finished run's payload on rank 0's main thread.
using PayloadSink = std::function<void(std::size_t index, std::string&& payload)>;

/// \brief Rank 0: runs `pending` (suite indices) on every rank and hands each payload to `sink`.
/// `run_hash` must match every worker's, else the session is aborted. Once `stop` is set, no
/// new run is handed out. Returns when every rank has stopped.
void mpi_coordinate(const MpiSession& session, const std::vector<std::size_t>& pending,
                    const RemoteCompute& compute, const PayloadSink& sink,
                    const std::atomic<bool>* stop, const std::string& run_hash);

/// Ranks other than 0: asks for runs and sends their payloads back until told to stop.
void mpi_serve(const MpiSession& session, const RemoteCompute& compute,
               const std::string& run_hash);

}  // namespace ctrlbench
