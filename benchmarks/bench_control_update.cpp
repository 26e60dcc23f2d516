// One control update of every registered controller, replaying the states of a recorded run
// (control_replay.hpp): on the paper's two-link arm (analytic nominal model) and on the planar
// three-link arm, the PUMA 560 and the Panda (nominal models from the shipped URDFs, by the
// recursive algorithms; Puma560Kdl and PandaKdl replay the same runs with KDL's).
#include <benchmark/benchmark.h>

#include <memory>

#include "bench_registration.hpp"
#include "control_replay.hpp"

namespace ctrlbench::bench {
namespace {

/// `slot` is built on the first call (a timing pass) and kept, so the allocation-counting pass
/// that follows sees the timed body alone.
void control_update(benchmark::State& state, const std::string& arm, const std::string& name,
                    std::unique_ptr<ReplayedController>& slot) {
  const ControlReplay& replay = ControlReplay::of(arm);
  if (!slot) slot = std::make_unique<ReplayedController>(replay, name);
  ReplayedController& c = *slot;
  const std::size_t samples = replay.size();
  std::size_t k = 0;
  for (auto _ : state) {
    c.update(k);
    benchmark::DoNotOptimize(c.torque().data());
    benchmark::DoNotOptimize(c.state_derivative().data());
    benchmark::ClobberMemory();
    k = k + 1 == samples ? 0 : k + 1;
  }
}

// The framework's own floor, measured before the other benchmarks so that the memory manager can
// subtract it (bench_main.cpp): Google Benchmark 1.7 allocates in its allocation-counting pass.
void BM_EmptyLoop_AllocationFloor(benchmark::State& state) {
  for (auto _ : state) benchmark::ClobberMemory();
}
BENCHMARK(BM_EmptyLoop_AllocationFloor);

}  // namespace

void register_control_update_benchmarks() {
  for (const auto& arm : replay_arms()) {
    for (const auto& name : ControllerRegistry::instance().names()) {
      auto slot = std::make_shared<std::unique_ptr<ReplayedController>>();
      benchmark::RegisterBenchmark(("BM_ControlUpdate_" + arm.label + "/" + name).c_str(),
                                   [label = arm.label, name, slot](benchmark::State& state) {
                                     control_update(state, label, name, *slot);
                                   });
    }
  }
}

}  // namespace ctrlbench::bench
