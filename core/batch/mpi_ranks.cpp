#include "core/batch/mpi_ranks.hpp"

#include <chrono>
#include <cstdio>
#include <deque>
#include <mutex>
#include <stdexcept>
#include <thread>

// The C API only: Open MPI's deprecated C++ bindings would need libmpi_cxx.
#define OMPI_SKIP_MPICXX 1
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>

namespace ctrlbench {

namespace {

// Worker -> rank 0: "ready" carries the worker's run hash, "result" a payload (preceded by its
// index in a kResultIndex message). Rank 0 -> worker: "work" with an index, or "stop".
enum Tag : int { kReady = 1, kResultIndex = 2, kResult = 3, kWork = 4, kStop = 5 };

void send_text(const std::string& text, int destination, int tag) {
  MPI_Send(text.data(), static_cast<int>(text.size()), MPI_CHAR, destination, tag, MPI_COMM_WORLD);
}

std::string receive_text(int source, int tag) {
  MPI_Status status;
  MPI_Probe(source, tag, MPI_COMM_WORLD, &status);
  int length = 0;
  MPI_Get_count(&status, MPI_CHAR, &length);
  std::string text(static_cast<std::size_t>(length), '\0');
  MPI_Recv(text.data(), length, MPI_CHAR, source, tag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  return text;
}

}  // namespace

bool mpi_built() { return true; }

MpiSession::MpiSession() {
  int provided = 0;
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  if (provided < MPI_THREAD_FUNNELED) {
    MPI_Finalize();
    throw std::runtime_error("the MPI library does not support MPI_THREAD_FUNNELED");
  }
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

MpiSession::~MpiSession() { MPI_Finalize(); }

int MpiSession::agree(int status) const {
  int worst = 0;
  MPI_Allreduce(&status, &worst, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  return worst;
}

void mpi_coordinate(const MpiSession& session, const std::vector<std::size_t>& pending,
                    const RemoteCompute& compute, const PayloadSink& sink,
                    const std::atomic<bool>* stop, const std::string& run_hash) {
  std::mutex mutex;
  std::size_t next = 0;
  const auto stopping = [&] { return stop != nullptr && stop->load(); };
  const auto take = [&](std::size_t& index) {
    const std::lock_guard<std::mutex> lock(mutex);
    if (stopping() || next >= pending.size()) return false;
    index = pending[next++];
    return true;
  };
  // Rank 0 computes too, on its own thread; its payloads wait here for the main thread.
  std::deque<std::pair<std::size_t, std::string>> local_results;
  std::atomic<bool> local_done{false};
  std::jthread local([&] {
    for (std::size_t index = 0; take(index);) {
      std::string payload = compute(index);
      const std::lock_guard<std::mutex> lock(mutex);
      local_results.emplace_back(index, std::move(payload));
    }
    local_done = true;
  });
  const auto drain_local = [&] {
    std::deque<std::pair<std::size_t, std::string>> ready;
    {
      const std::lock_guard<std::mutex> lock(mutex);
      ready.swap(local_results);
    }
    for (auto& [index, payload] : ready) sink(index, std::move(payload));
  };

  int active_workers = session.size() - 1;
  while (active_workers > 0 || !local_done.load()) {
    drain_local();
    int flag = 0;
    MPI_Status status;
    MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &status);
    if (flag == 0) {
      // Open MPI polls while it waits; a short sleep leaves the core to the computing threads.
      std::this_thread::sleep_for(std::chrono::microseconds(200));
      continue;
    }
    const int source = status.MPI_SOURCE;
    if (status.MPI_TAG == kReady) {
      const std::string hash = receive_text(source, kReady);
      if (hash != run_hash) {
        std::fprintf(stderr,
                     "error: MPI rank %d loaded other runs (run hash %.12s, rank 0 has %.12s): "
                     "every rank must read the same suite\n",
                     source, hash.c_str(), run_hash.c_str());
        MPI_Abort(MPI_COMM_WORLD, 2);
      }
    } else {
      unsigned long long index = 0;
      MPI_Recv(&index, 1, MPI_UNSIGNED_LONG_LONG, source, kResultIndex, MPI_COMM_WORLD,
               MPI_STATUS_IGNORE);
      sink(static_cast<std::size_t>(index), receive_text(source, kResult));
    }
    std::size_t index = 0;
    if (take(index)) {
      const auto wire = static_cast<unsigned long long>(index);
      MPI_Send(&wire, 1, MPI_UNSIGNED_LONG_LONG, source, kWork, MPI_COMM_WORLD);
    } else {
      MPI_Send(nullptr, 0, MPI_CHAR, source, kStop, MPI_COMM_WORLD);
      --active_workers;
    }
  }
  local.join();
  drain_local();
}

void mpi_serve(const MpiSession&, const RemoteCompute& compute, const std::string& run_hash) {
  send_text(run_hash, 0, kReady);
  for (;;) {
    MPI_Status status;
    MPI_Probe(0, MPI_ANY_TAG, MPI_COMM_WORLD, &status);
    if (status.MPI_TAG == kStop) {
      MPI_Recv(nullptr, 0, MPI_CHAR, 0, kStop, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      return;
    }
    unsigned long long index = 0;
    MPI_Recv(&index, 1, MPI_UNSIGNED_LONG_LONG, 0, kWork, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    const std::string payload = compute(static_cast<std::size_t>(index));
    MPI_Send(&index, 1, MPI_UNSIGNED_LONG_LONG, 0, kResultIndex, MPI_COMM_WORLD);
    send_text(payload, 0, kResult);
  }
}

}  // namespace ctrlbench
