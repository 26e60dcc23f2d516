// Google Benchmark entry point with an allocation-counting memory manager: every benchmark also
// reports allocs_per_iter, which must be 0 for control updates and right-hand-side evaluations.
// Google Benchmark 1.7 allocates inside its own allocation-counting pass, so main() first runs
// BM_EmptyLoop_AllocationFloor alone, silently, and the manager subtracts what that empty body
// "allocated" from every benchmark after it: the counts are those of the bodies.
// Controller plugins listed in CTRLBENCH_BENCH_PLUGINS (paths, ':'-separated) are loaded first, so
// their updates are timed next to the built-in ones: BM_ControlUpdate_TwoLink/<plugin controller>.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "bench_registration.hpp"
#include "core/diagnostics/allocation_counter.hpp"
#include "core/error.hpp"
#include "core/plugin/plugin_loader.hpp"

namespace {

class AllocationCountingManager final : public benchmark::MemoryManager {
 public:
  void Start() override { ctrlbench::start_counting_allocations(); }
  void Stop(Result& result) override {
    const auto count = static_cast<int64_t>(ctrlbench::stop_counting_allocations());
    if (calibrating_) floor_ = count;
    result.num_allocs = count - floor_;
    result.max_bytes_used = 0;
  }
  void Stop(Result* result) override { Stop(*result); }

  void set_calibrating(bool on) { calibrating_ = on; }
  int64_t floor() const { return floor_; }

 private:
  bool calibrating_ = false;
  int64_t floor_ = 0;
};

/// Swallows the calibration run's output.
class SilentReporter final : public benchmark::BenchmarkReporter {
 public:
  bool ReportContext(const Context&) override { return true; }
  void ReportRuns(const std::vector<Run>&) override {}
};

}  // namespace

int main(int argc, char** argv) {
  if (const char* plugins = std::getenv("CTRLBENCH_BENCH_PLUGINS")) {
    std::stringstream list(plugins);
    for (std::string plugin; std::getline(list, plugin, ':');) {
      if (plugin.empty()) continue;
      try {
        ctrlbench::load_plugin(plugin);
      } catch (const ctrlbench::InputError& error) {
        std::fprintf(stderr, "error: %s\n", error.what());
        return 2;
      }
    }
  }
  AllocationCountingManager manager;
  benchmark::RegisterMemoryManager(&manager);
  ctrlbench::bench::register_control_update_benchmarks();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  {
    // With --benchmark_out the calibration's JSON goes to that file first; the run below
    // rewrites the file from the start.
    SilentReporter silent;
    manager.set_calibrating(true);
    benchmark::RunSpecifiedBenchmarks(&silent, "^BM_EmptyLoop_AllocationFloor$");
    manager.set_calibrating(false);
  }
  benchmark::AddCustomContext("allocation_floor_subtracted", std::to_string(manager.floor()));
  benchmark::RunSpecifiedBenchmarks();
  benchmark::RegisterMemoryManager(nullptr);
  benchmark::Shutdown();
  return 0;
}
