// A look at a run while it runs, which may end it early. Tuning watches each training case of a
// candidate and stops it once the candidate can no longer be the best or has broken the budget
// (tuning/early_stop.hpp): the rest of the run could not change the verdict. The loops ask the
// watch after each logged sample; a watch checks the log so far, usually every few hundred
// samples, and may allocate when it does, so a watched run is for tuning, never for a timing.
#pragma once

#include <optional>
#include <string>

#include "core/sim/trajectory_log.hpp"

namespace ctrlbench {

// Declared with the metrics (core/metrics/run_metrics.hpp), which sit above the simulation.
struct MetricSettings;

class RunWatch {
 public:
  RunWatch() = default;
  RunWatch(const RunWatch&) = delete;
  RunWatch& operator=(const RunWatch&) = delete;
  virtual ~RunWatch() = default;

  /// Before the run: the settings its metrics are computed with.
  virtual void start(const MetricSettings& settings) = 0;

  /// After a sample is logged: why the run should end now (status kStopped), or nullopt.
  virtual std::optional<std::string> check(const TrajectoryLog& log) = 0;
};

}  // namespace ctrlbench
