// How one run ended, as one status: it reached its horizon (ok), the closed loop blew up
// (diverged), its wall-clock budget ran out (timeout), it could not be carried out (error: a
// model's solver failed, or building it threw), a stop was requested (interrupted: not a
// result, never recorded; --resume runs it again), or a watch ended it early (stopped: only
// tuning watches runs, core/sim/run_watch.hpp).
#pragma once

#include <string>
#include <vector>

#include "core/params/name_table.hpp"

namespace ctrlbench {

enum class RunStatus { kOk, kDiverged, kTimeout, kError, kInterrupted, kStopped };

/// The statuses as the report writes them ("interrupted" and "stopped" are never written: they
/// are no results).
inline constexpr NameTable<RunStatus, 6> kRunStatusNames{{{RunStatus::kOk, "ok"},
                                                          {RunStatus::kDiverged, "diverged"},
                                                          {RunStatus::kTimeout, "timeout"},
                                                          {RunStatus::kError, "error"},
                                                          {RunStatus::kInterrupted, "interrupted"},
                                                          {RunStatus::kStopped, "stopped"}}};

inline std::string status_name(RunStatus status) { return name_of(kRunStatusNames, status); }

struct SimulationOutcome {
  RunStatus status = RunStatus::kOk;
  double end_time = 0.0;  ///< horizon, or the time the run was stopped
  std::string reason;     ///< why it diverged, what ran out, or what failed; empty when ok
  /// [q; dq; xc] before the failing step (diverged, timeout and error); empty otherwise.
  std::vector<double> last_finite_state;
  long long rhs_evaluations = 0;
  long long control_updates = 0;  ///< sampled-data mode: controller evaluations
  long long integrator_steps = 0;
  long long controller_allocations = 0;  ///< heap allocations inside the controller's compute()
};

}  // namespace ctrlbench
