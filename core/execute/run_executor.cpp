#include "core/execute/run_executor.hpp"

#include <chrono>

#include "core/control/column_names.hpp"
#include "core/control/controller.hpp"
#include "core/metrics/run_metrics.hpp"
#include "core/model/plant_builder.hpp"
#include "core/scenario/disturbance.hpp"
#include "core/scenario/reference_trajectory.hpp"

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

void simulate(const RunSpec& spec, const std::atomic<bool>* stop_requested, RunWatch* watch,
              RunResult& result) {
  PlantModels models = spec.plant.instantiate();
  std::optional<JointFriction> friction;
  if (!spec.plant.friction.is_null()) {
    friction = JointFriction::from_json(spec.plant.friction, models.truth->dof());
  }
  const Plant plant(std::move(models.truth), std::move(friction),
                    std::move(models.truth_with_payload), models.payload_time);

  // The controller is configured with the nominal model only; the true one stays in `plant`.
  auto controller = ControllerRegistry::instance().create(spec.controller.type);
  controller->configure(spec.controller.params, *models.nominal, controller_design(spec));
  auto reference = ReferenceRegistry::instance().create(spec.reference.type);
  reference->configure(spec.reference.params, plant.dof());
  auto disturbance = DisturbanceRegistry::instance().create(spec.disturbance.type);
  disturbance->configure(spec.disturbance.params, plant.dof());

  const SettlingBound bound = controller->declared_bound();
  result.declared_bound = bound;
  result.derived_gains = controller->derived_gains();
  result.state_names = controller->state_names();
  result.signal_names = controller->signal_names();
  if (const std::string problem = column_names_problem(*controller); !problem.empty()) {
    throw std::runtime_error(problem);
  }

  ClosedLoopSystem system(plant, *controller, *reference, *disturbance,
                          Actuator(plant.dof(), spec.settings));
  const Simulator simulator(spec.settings);
  const Eigen::Index n = plant.dof();
  OdeState x0(system.state_size());
  Eigen::Map<Vector>(x0.data(), n) = spec.q0;
  Eigen::Map<Vector>(x0.data() + n, n) = spec.dq0;
  Vector xc0 = Vector::Zero(controller->state_size());
  controller->initial_state(xc0);
  Eigen::Map<Vector>(x0.data() + 2 * n, controller->state_size()) = xc0;

  const MetricSettings metric_settings = metric_settings_of(spec, bound);
  if (watch != nullptr) watch->start(metric_settings);
  result.log.emplace(n, result.state_names, result.signal_names, simulator.expected_samples());
  result.outcome = simulator.run(system, x0, *result.log, stop_requested, watch);
  result.status = result.outcome.status;
  if (result.status == RunStatus::kError) result.error = result.outcome.reason;
  if (result.status != RunStatus::kOk) return;

  result.metrics = compute_run_metrics(*result.log, metric_settings);
}

}  // namespace

RunResult execute_run(const RunSpec& spec, const std::atomic<bool>* stop_requested,
                      RunWatch* watch) {
  RunResult result;
  result.id = spec.id;
  const auto start = std::chrono::steady_clock::now();
  try {
    simulate(spec, stop_requested, watch, result);
  } catch (const std::exception& error) {
    // A controller that gives up because a stop was requested (a Python update after Ctrl-C)
    // ends an interrupted run, not a failed one.
    const bool stopping = stop_requested != nullptr && stop_requested->load();
    result.status = stopping ? RunStatus::kInterrupted : RunStatus::kError;
    result.error = stopping ? std::string() : error.what();
    result.metrics = nullptr;
  }
  result.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace ctrlbench
