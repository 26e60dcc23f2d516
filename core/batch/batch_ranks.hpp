// The processes of one batch: this process alone, its items on local threads, or the MPI ranks
// of `mpirun -np P ctrlbench COMMAND --mpi`, rank 0 handing the items out. A command makes one,
// has every rank agree after each step that may fail (a rank that could not read its input
// stops the others before any item starts), and dispatches its items through it. Each item's
// result reaches rank 0 as a payload (text) in the order the items finish, so a command writes
// the same files from threads, from ranks or from one process.
#pragma once

#include <atomic>
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/batch/mpi_ranks.hpp"

namespace ctrlbench {

/// The payloads of a group of items, one per item, in their order.
using GroupCompute = std::function<std::vector<std::string>(const std::vector<std::size_t>& items)>;

class BatchRanks {
 public:
  /// \brief Joins the MPI ranks when `mpi`; throws InputError at "--mpi" when this build has no
  /// MPI.
  explicit BatchRanks(bool mpi);

  bool mpi() const { return session_.has_value(); }
  /// The process that reads, prints and writes: rank 0, or the only one.
  bool root() const { return !session_ || session_->rank() == 0; }

  /// The largest of every rank's status (0: ready); this process's own without MPI.
  int agree(int status) const { return session_ ? session_->agree(status) : status; }

  /// \brief The root: computes every item of `pending` and hands each payload to `sink`, one
  /// call at a time. Locally the items run on `jobs` threads (1: the calling thread, in order);
  /// under MPI on every rank, which must all have the same `batch_hash`. Once `stop` is set, no
  /// new item starts. An exception from `sink` stops the batch and is rethrown.
  void dispatch(const std::vector<std::size_t>& pending, unsigned jobs,
                const RemoteCompute& compute, const PayloadSink& sink,
                const std::atomic<bool>* stop, const std::string& batch_hash) const;

  /// \brief As dispatch(), with items computed in groups: locally, consecutive items of
  /// `pending` with equal non-empty `keys` (one per item of `pending`) go to `compute_group` up
  /// to `group_size` at a time, which returns one payload per item in their order; under MPI
  /// each item goes alone. A group's payloads must be those of its items computed alone.
  void dispatch_grouped(const std::vector<std::size_t>& pending,
                        const std::vector<std::string>& keys, std::size_t group_size, unsigned jobs,
                        const GroupCompute& compute_group, const PayloadSink& sink,
                        const std::atomic<bool>* stop, const std::string& batch_hash) const;

  /// \brief Ranks other than 0: computes the items rank 0 hands out until it says stop.
  void serve(const RemoteCompute& compute, const std::string& batch_hash) const;

 private:
  std::optional<MpiSession> session_;
};

}  // namespace ctrlbench
