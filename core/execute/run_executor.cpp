#include "core/execute/run_executor.hpp"

#include <algorithm>
#include <chrono>
#include <memory>

#include <fmt/format.h>

#include "core/batch/item_groups.hpp"
#include "core/control/column_names.hpp"
#include "core/control/controller.hpp"
#include "core/metrics/run_metrics.hpp"
#include "core/model/plant.hpp"
#include "core/model/plant_builder.hpp"
#include "core/scenario/disturbance.hpp"
#include "core/scenario/reference_trajectory.hpp"
#include "core/sim/lockstep_loop.hpp"

namespace ctrlbench {

namespace {

/// What the run's metrics are computed with: its bands and limit, and the steady window from
/// the controller's declared bound when that falls inside the horizon.
MetricSettings metric_settings_of(const RunSpec& spec, const SettlingBound& bound) {
  MetricSettings metric_settings;
  metric_settings.settling_bands = spec.settling_bands;
  metric_settings.declared_bound = bound.seconds;
  metric_settings.torque_limit = spec.settings.torque_limit;
  if (bound.seconds && *bound.seconds < spec.settings.horizon) {
    metric_settings.steady_window_start = *bound.seconds;
    metric_settings.steady_window_source = "declared bound";
  } else {
    metric_settings.steady_window_start = spec.steady_window_start;
    metric_settings.steady_window_source = "scenario";
  }
  return metric_settings;
}

}  // namespace

ControllerDesign controller_design(const RunSpec& spec) {
  const auto to_vector = [](const std::vector<double>& values) {
    return Eigen::Map<const Vector>(values.data(), static_cast<Eigen::Index>(values.size())).eval();
  };
  return {to_vector(spec.settings.torque_limit), to_vector(spec.settings.torque_rate_limit)};
}

SettlingBound declared_settling_bound(const RunSpec& spec) {
  PlantModels models = spec.plant.instantiate();
  auto controller = ControllerRegistry::instance().create(spec.controller.type);
  controller->configure(spec.controller.params, *models.nominal, controller_design(spec));
  return controller->declared_bound();
}

namespace {

/// A run's objects, built from its spec and ready to simulate. Held by pointer: the closed loop
/// refers to the others.
struct PreparedRun {
  std::unique_ptr<Plant> plant;
  std::unique_ptr<Controller> controller;
  std::unique_ptr<ReferenceTrajectory> reference;
  std::unique_ptr<Disturbance> disturbance;
  std::unique_ptr<ClosedLoopSystem> system;
  OdeState x0;
  MetricSettings metric_settings;
};

/// Builds the run's objects and fills in what `result` knows before it is simulated, its log
/// sized. Throws when the run cannot be built.
std::unique_ptr<PreparedRun> prepare(const RunSpec& spec, RunWatch* watch, RunResult& result) {
  auto run = std::make_unique<PreparedRun>();
  PlantModels models = spec.plant.instantiate();
  std::optional<JointFriction> friction;
  if (!spec.plant.friction.is_null()) {
    friction = JointFriction::from_json(spec.plant.friction, models.truth->dof());
  }
  run->plant = std::make_unique<Plant>(std::move(models.truth), std::move(friction),
                                       std::move(models.truth_with_payload), models.payload_time);
  const Plant& plant = *run->plant;

  // The controller is configured with the nominal model only; the true one stays in `plant`.
  run->controller = ControllerRegistry::instance().create(spec.controller.type);
  run->controller->configure(spec.controller.params, *models.nominal, controller_design(spec));
  run->reference = ReferenceRegistry::instance().create(spec.reference.type);
  run->reference->configure(spec.reference.params, plant.dof());
  run->disturbance = DisturbanceRegistry::instance().create(spec.disturbance.type);
  run->disturbance->configure(spec.disturbance.params, plant.dof());

  const SettlingBound bound = run->controller->declared_bound();
  result.declared_bound = bound;
  result.derived_gains = run->controller->derived_gains();
  result.state_names = run->controller->state_names();
  result.signal_names = run->controller->signal_names();
  if (const std::string problem = column_names_problem(*run->controller); !problem.empty()) {
    throw std::runtime_error(problem);
  }

  run->system =
      std::make_unique<ClosedLoopSystem>(plant, *run->controller, *run->reference,
                                         *run->disturbance, Actuator(plant.dof(), spec.settings));
  const Eigen::Index n = plant.dof();
  const Eigen::Index m = run->controller->state_size();
  run->x0.assign(run->system->state_size(), 0.0);
  Eigen::Map<Vector>(run->x0.data(), n) = spec.q0;
  Eigen::Map<Vector>(run->x0.data() + n, n) = spec.dq0;
  Vector xc0 = Vector::Zero(m);
  run->controller->initial_state(xc0);
  Eigen::Map<Vector>(run->x0.data() + 2 * n, m) = xc0;

  run->metric_settings = metric_settings_of(spec, bound);
  if (watch != nullptr) watch->start(run->metric_settings);
  result.log.emplace(n, result.state_names, result.signal_names,
                     Simulator(spec.settings).expected_samples());
  return run;
}

/// The result of a simulated run: its status and, when it finished, its metrics.
void conclude(const PreparedRun& run, SimulationOutcome outcome, RunResult& result) {
  result.outcome = std::move(outcome);
  result.status = result.outcome.status;
  if (result.status == RunStatus::kError) result.error = result.outcome.reason;
  if (result.status != RunStatus::kOk) return;
  result.metrics = compute_run_metrics(*result.log, run.metric_settings);
}

/// A run that failed before or while it was simulated: an error, or interrupted when a stop
/// was requested (a Python update that gives up after Ctrl-C ends an interrupted run).
void record_failure(const std::exception& error, const std::atomic<bool>* stop_requested,
                    RunResult& result) {
  const bool stopping = stop_requested != nullptr && stop_requested->load();
  result.status = stopping ? RunStatus::kInterrupted : RunStatus::kError;
  result.error = stopping ? std::string() : error.what();
  result.metrics = nullptr;
}

/// Runs that take a lane, integrated in lockstep (core/sim/lockstep_loop.hpp).
void simulate_in_lanes(std::span<const RunSpec* const> specs, std::span<PreparedRun* const> runs,
                       std::span<RunWatch* const> watches, const std::atomic<bool>* stop_requested,
                       std::span<RunResult* const> results) {
  std::vector<std::unique_ptr<SampledDataLoop>> loops;
  std::vector<LockstepLane> lanes;
  for (std::size_t k = 0; k < runs.size(); ++k) {
    loops.push_back(
        std::make_unique<SampledDataLoop>(specs[k]->settings, *runs[k]->system, *results[k]->log));
    lanes.push_back(
        {loops.back().get(), runs[k]->system.get(), &runs[k]->x0, stop_requested, watches[k]});
    // Runs of a sweep usually meet the same disturbance: one evaluation serves them all.
    for (std::size_t j = 0; j < k && !runs[k]->system->disturbance_depends_on_state(); ++j) {
      if (specs[j]->disturbance.type == specs[k]->disturbance.type &&
          specs[j]->disturbance.params == specs[k]->disturbance.params) {
        lanes.back().disturbance_of = static_cast<int>(j);
        break;
      }
    }
  }
  std::vector<SimulationOutcome> outcomes = run_in_lockstep(lanes, specs.front()->settings);
  for (std::size_t k = 0; k < runs.size(); ++k) {
    conclude(*runs[k], std::move(outcomes[k]), *results[k]);
  }
}

/// One run alone: in a lane of its own when it takes one (the bytes it gives in any group),
/// else through the Simulator.
void simulate(const RunSpec& spec, PreparedRun& run, const std::atomic<bool>* stop_requested,
              RunWatch* watch, RunResult& result) {
  if (takes_lane(spec.settings, *run.system)) {
    const RunSpec* specs[] = {&spec};
    PreparedRun* runs[] = {&run};
    RunWatch* watches[] = {watch};
    RunResult* results[] = {&result};
    simulate_in_lanes(specs, runs, watches, stop_requested, results);
    return;
  }
  SimulationOutcome outcome =
      Simulator(spec.settings).run(*run.system, run.x0, *result.log, stop_requested, watch);
  conclude(run, std::move(outcome), result);
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

RunResult execute_run(const RunSpec& spec, const std::atomic<bool>* stop_requested,
                      RunWatch* watch) {
  RunResult result;
  result.id = spec.id;
  const auto start = std::chrono::steady_clock::now();
  try {
    const std::unique_ptr<PreparedRun> run = prepare(spec, watch, result);
    simulate(spec, *run, stop_requested, watch, result);
  } catch (const std::exception& error) {
    record_failure(error, stop_requested, result);
  }
  result.wall_seconds = seconds_since(start);
  return result;
}

std::string lockstep_key(const RunSpec& spec) {
  const SimulationSettings& s = spec.settings;
  if (s.mode != SimulationMode::kSampledData || s.integrator != IntegratorType::kRk4) return "";
  // A group holds its runs' time series at once: runs with large ones go alone, so that a
  // group needs at most kMaxLanes x kLockstepLogBytes beyond what one run needs.
  if (spec.cost.log_bytes > kLockstepLogBytes) return "";
  return fmt::format("{}|{}|{}|{}|{}|{}", spec.plant.type, spec.plant.dof, s.dt, s.horizon,
                     s.log_period, s.control_period);
}

std::vector<std::vector<std::size_t>> lockstep_groups(std::span<const RunSpec* const> specs,
                                                      std::size_t workers) {
  std::vector<std::string> keys;
  for (const RunSpec* spec : specs) keys.push_back(lockstep_key(*spec));
  return group_consecutive(keys, static_cast<std::size_t>(kMaxLanes), workers);
}

std::vector<RunResult> execute_run_group(std::span<const RunSpec* const> specs,
                                         const std::atomic<bool>* stop_requested,
                                         std::span<RunWatch* const> watches) {
  std::vector<RunResult> results(specs.size());
  std::vector<std::unique_ptr<PreparedRun>> runs(specs.size());
  const auto watch_of = [&](std::size_t k) { return watches.empty() ? nullptr : watches[k]; };
  const auto start = std::chrono::steady_clock::now();
  std::vector<std::size_t> laned;
  std::vector<std::string> laned_keys;
  for (std::size_t k = 0; k < specs.size(); ++k) {
    results[k].id = specs[k]->id;
    try {
      runs[k] = prepare(*specs[k], watch_of(k), results[k]);
      std::string key = lockstep_key(*specs[k]);
      if (takes_lane(specs[k]->settings, *runs[k]->system) && !key.empty()) {
        laned.push_back(k);
        laned_keys.push_back(std::move(key));
      } else {
        simulate(*specs[k], *runs[k], stop_requested, watch_of(k), results[k]);
      }
    } catch (const std::exception& error) {
      record_failure(error, stop_requested, results[k]);
      runs[k].reset();
    }
  }
  // The runs that take lanes, in groups of runs that share their events, at most kMaxLanes each.
  for (const std::vector<std::size_t>& positions :
       group_consecutive(laned_keys, static_cast<std::size_t>(kMaxLanes))) {
    std::vector<const RunSpec*> group_specs;
    std::vector<PreparedRun*> group_runs;
    std::vector<RunWatch*> group_watches;
    std::vector<RunResult*> group_results;
    for (const std::size_t position : positions) {
      const std::size_t k = laned[position];
      group_specs.push_back(specs[k]);
      group_runs.push_back(runs[k].get());
      group_watches.push_back(watch_of(k));
      group_results.push_back(&results[k]);
    }
    try {
      simulate_in_lanes(group_specs, group_runs, group_watches, stop_requested, group_results);
    } catch (const std::exception& error) {
      for (RunResult* result : group_results) record_failure(error, stop_requested, *result);
    }
  }
  // The group's time, shared: a run's own time is not measurable in lockstep.
  const double seconds =
      seconds_since(start) / static_cast<double>(std::max<std::size_t>(1, specs.size()));
  for (RunResult& result : results) result.wall_seconds = seconds;
  return results;
}

}  // namespace ctrlbench
