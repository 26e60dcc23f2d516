// The settings of a run, declared once each with the same mechanism as a component's
// parameters (core/params/parameter_binding.hpp): how it is simulated (horizon, mode, periods,
// wall-clock budget), its integrator, its divergence bound, its actuator, its sensors and what
// its metrics measure. The suite reader resolves a run's objects against these declarations,
// `ctrlbench schema` prints them, and the resolved run in the report is written from them, so
// the three cannot disagree. Rules that tie keys together (a step that divides a period, a rate
// limit that needs sampled-data mode) are checked by the reader after resolution.
#pragma once

#include <optional>
#include <vector>

#include "core/params/parameter_binding.hpp"
#include "core/sim/simulation_settings.hpp"

namespace ctrlbench::run_settings {

/// What a run's "metrics" object asks for.
struct MetricRequest {
  std::vector<double> settling_bands;  ///< rad; one settling time (and table column) per band
  std::optional<double> steady_window_start;  ///< s; absent: half the horizon
};

/// The keys of the run object itself: horizon, mode, control_period, log_period,
/// wall_time_limit.
const ParameterBinding<SimulationSettings>& timing();
/// The run's "integrator" object.
const ParameterBinding<SimulationSettings>& integrator();
/// The run's "divergence" object.
const ParameterBinding<SimulationSettings>& divergence();
/// The run's "actuator" object: torque and rate limits, none by default.
const ParameterBinding<SimulationSettings>& actuator();
/// The run's "sensing" object (sampled-data mode).
const ParameterBinding<SensorSettings>& sensing();
/// The run's "metrics" object.
const ParameterBinding<MetricRequest>& metrics();

}  // namespace ctrlbench::run_settings
