// Builds the objects of one run from its spec (true plant, nominal model, controller, reference,
// disturbance), simulates it and computes its metrics. A run never throws: failures become a
// status in the result, so a suite always goes on to the next run.
#pragma once

#include <atomic>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "core/control/controller.hpp"
#include "core/sim/run_watch.hpp"
#include "core/sim/simulator.hpp"
#include "core/sim/trajectory_log.hpp"
#include "core/suite/run_spec.hpp"

namespace ctrlbench {

struct RunResult {
  std::string id;
  /// outcome.status once simulated; kError when the run could not be built.
  RunStatus status = RunStatus::kError;
  std::string error;  ///< kError: what went wrong
  SimulationOutcome outcome;
  std::optional<TrajectoryLog> log;
  nlohmann::json derived_gains;
  nlohmann::json declared_bound;
  nlohmann::json metrics;  ///< null unless status is kOk
  std::vector<std::string> state_names;
  std::vector<std::string> signal_names;
  double wall_seconds = 0.0;  ///< not part of the report: it differs between identical runs
};

/// The design information a run gives its controller: the actuator limits it declares.
ControllerDesign controller_design(const RunSpec& spec);

/// The settling bound the run's controller declares, configured on the run's nominal model
/// as the run would configure it, without simulating.
SettlingBound declared_settling_bound(const RunSpec& spec);

/// \param stop_requested see Simulator::run: an interrupted run has status kInterrupted and no
/// metrics; it is not a result.
/// \param watch see Simulator::run: a run it stops has status kStopped and no metrics; the
/// watch keeps what it saw.
RunResult execute_run(const RunSpec& spec, const std::atomic<bool>* stop_requested = nullptr,
                      RunWatch* watch = nullptr);

}  // namespace ctrlbench
