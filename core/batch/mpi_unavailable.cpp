// --mpi in a build without MPI: every entry point says how to get it.
#include <stdexcept>

#include "core/batch/mpi_ranks.hpp"

namespace ctrlbench {

namespace {

[[noreturn]] void unavailable() { throw std::logic_error("this ctrlbench was built without MPI"); }

}  // namespace

bool mpi_built() { return false; }

MpiSession::MpiSession() { unavailable(); }

MpiSession::~MpiSession() = default;

int MpiSession::agree(int status) const { return status; }

void mpi_coordinate(const MpiSession&, const std::vector<std::size_t>&, const RemoteCompute&,
                    const PayloadSink&, const std::atomic<bool>*, const std::string&) {
  unavailable();
}

void mpi_serve(const MpiSession&, const RemoteCompute&, const std::string&) { unavailable(); }

}  // namespace ctrlbench
