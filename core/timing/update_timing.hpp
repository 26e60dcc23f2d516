// The cost of a controller's update as a user reads it (`ctrlbench timing`): the states of a
// recorded run replayed through compute(), each update timed alone, after warm-up passes.
//   latency  median, p90, p99, p99.9 and max over every timed update (ns), less the cost of
//            reading the clock (the median of empty timed regions, measured first)
//   cv       the spread of the passes: standard deviation / mean of the per-pass mean latencies;
//            above 10 % the machine was busy or the core changed (pin it: taskset -c N)
//   instructions  per update, from the CPU's counter (perf_event_open, user space only) over one
//            untimed pass; "not available" where the kernel or a virtual machine refuses it
//   allocations   heap allocations made inside compute() over every pass (0 for a real-time law)
//   verdict  against a control period: the rate fits when p99.9 is below the period, with a
//            margin of period / p99.9; the largest rate with a 10x margin is 1 / (10 p99.9)
// docs/timing.md describes it, with the warm-up and core pinning.
#pragma once

#include <cstddef>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "core/execute/run_executor.hpp"
#include "core/suite/run_spec.hpp"
#include "core/timing/machine_description.hpp"

namespace ctrlbench {

struct TimingOptions {
  int passes = 20;        ///< timed passes over the recorded states
  int warmup_passes = 3;  ///< untimed passes first: caches, branch predictors, clock frequency
  double rate_hz = 0.0;   ///< the control rate to judge against; 0: the run's (1 kHz continuous)
};

/// The most updates one timing times: each keeps its latency (8 bytes) for the quantiles, so the
/// limit holds the latencies to 400 MB. `passes` times the recorded samples must stay below it.
inline constexpr long long kMaxTimedUpdates = 50'000'000;
/// The most passes, timed or warm-up, a timing makes.
inline constexpr int kMaxTimingPasses = 1'000'000;

/// The CV above which a timing is flagged as noisy.
inline constexpr double kTimingCvWarning = 0.10;
/// The margin the "largest rate" of a verdict keeps.
inline constexpr double kTimingRateMargin = 10.0;

struct UpdateTiming {
  std::string run_id;  ///< the recorded run replayed
  std::string controller;
  std::string origin;       ///< "built-in" or the plugin's file
  bool optimized = true;    ///< false: a plugin compiled without optimisation
  std::size_t updates = 0;  ///< timed updates (passes x recorded states)
  double median_ns = 0.0, p90_ns = 0.0, p99_ns = 0.0, p999_ns = 0.0, max_ns = 0.0;
  double clock_overhead_ns = 0.0;  ///< subtracted from every timed update
  double cv = 0.0;
  std::optional<double> instructions;    ///< per update
  std::string instructions_unavailable;  ///< why not, and what to do, when instructions is empty
  MachineDescription machine;            ///< where it was measured
  std::size_t allocations = 0;
  double rate_hz = 0.0;      ///< the rate judged against
  double margin = 0.0;       ///< period / p99.9
  double max_rate_hz = 0.0;  ///< 1 / (10 p99.9)

  bool noisy() const { return cv > kTimingCvWarning; }
  /// "fits 1 kHz with 40x margin (10x margin up to 4 kHz)", or "does not fit 1 kHz (...)".
  std::string verdict() const;
  nlohmann::json to_json() const;
};

/// \brief Replays the log of `recorded` (a finished run of `spec` with its log) through a fresh
/// controller configured as the run's, on the run's nominal model. Throws std::runtime_error when
/// the run has no log or its controller cannot be built.
UpdateTiming time_controller_updates(const RunSpec& spec, const RunResult& recorded,
                                     const TimingOptions& options = {});

/// "1 kHz", "250 Hz", "2.5 kHz", "1.2 MHz".
std::string format_rate(double hz);

}  // namespace ctrlbench
