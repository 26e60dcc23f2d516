// Bounds on the work and memory of one run, checked before anything runs. A horizon of 2e4 s
// logged at 1 kHz, or a step of 1e-12 s, is a typo more often than an intent; the refusal gives
// the estimate and says how to raise the bound (the suite's "limits", or --max-steps and
// --max-log-mb on the command line).
#pragma once

#include <cstddef>
#include <string>

#include <nlohmann/json.hpp>

#include "core/params/parameter_schema.hpp"
#include "core/sim/simulation_settings.hpp"

namespace ctrlbench {

/// The most settling bands a run may ask for: each is a column of every table.
inline constexpr std::size_t kMaxSettlingBands = 16;

/// What one run will cost, from its settings alone.
struct RunCostEstimate {
  double steps = 0.0;        ///< integrator steps plus control updates
  double log_samples = 0.0;  ///< rows of the time series
  double log_bytes = 0.0;    ///< the time series in memory and as CSV text
};

/// The estimate for a run of `dof` joints whose controller has `state_count` internal states and
/// `signal_count` logged signals. An engine-stepped plant steps at `engine_step`; a
/// Dormand-Prince run adapts its step, so only its log and control instants are counted (its
/// steps are bounded at run time by the same limit).
RunCostEstimate estimate_run_cost(const SimulationSettings& settings, long dof, long state_count,
                                  long signal_count, double engine_step);

/// The bounds in force.
struct RunLimits {
  double max_steps = 1e8;           ///< about a minute of a 2-DOF arm's RK4 steps
  double max_log_megabytes = 1024;  ///< the time series of one run, in memory
};

/// The suite's "limits" object: its keys, defaults, ranges and meaning.
const ParameterSchema& run_limits_schema();

/// The limits from the suite's resolved "limits" object, with the command line's values (when
/// not 0) in place of the suite's.
RunLimits resolve_run_limits(const nlohmann::json& resolved, double max_steps_option,
                             double max_log_megabytes_option);

/// Throws InputError at `json_path` when `estimate` exceeds `limits`, with the estimate and how to
/// raise the bound.
void require_within_limits(const RunCostEstimate& estimate, const RunLimits& limits,
                           const std::string& run_id, const std::string& json_path);

}  // namespace ctrlbench
