// Builds the objects of one run from its spec (true plant, nominal model, controller, reference,
// disturbance), simulates it and computes its metrics. A run never throws: failures become a
// status in the result, so a suite always goes on to the next run.
#pragma once

#include <atomic>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/control/controller.hpp"
#include "core/model/lane_dynamics.hpp"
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

/// The largest time series (estimated, RunSpec::cost) of a run that shares a lockstep group.
inline constexpr double kLockstepLogBytes = 64.0 * 1024.0 * 1024.0;

/// \brief Which runs may be executed together (execute_run_group): equal non-empty keys. Runs
/// in sampled-data mode with a fixed RK4 step and a time series of at most kLockstepLogBytes,
/// keyed by their plant kind and their events.
std::string lockstep_key(const RunSpec& spec);

/// \brief Positions of `specs` in groups for execute_run_group on `workers` threads:
/// consecutive runs with equal lockstep keys, at most kMaxLanes a group, as many groups for
/// each worker (core/batch/item_groups.hpp).
std::vector<std::vector<std::size_t>> lockstep_groups(std::span<const RunSpec* const> specs,
                                                      std::size_t workers);

/// \brief The runs, each as execute_run would run it, those that take lanes integrated in
/// lockstep groups (core/sim/lockstep_loop.hpp): the results are execute_run's, byte for byte,
/// in any grouping, and faster per run. `watches` is empty or one per run. A run's
/// wall_seconds is the group's time shared out.
std::vector<RunResult> execute_run_group(std::span<const RunSpec* const> specs,
                                         const std::atomic<bool>* stop_requested = nullptr,
                                         std::span<RunWatch* const> watches = {});

}  // namespace ctrlbench
