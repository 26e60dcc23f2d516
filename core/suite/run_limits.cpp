#include "core/suite/run_limits.hpp"

#include <cmath>

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/params/range.hpp"

namespace ctrlbench {
namespace {

/// Bytes of one logged number: 8 in the log, and up to 24 characters of its CSV text.
constexpr double kBytesPerLoggedNumber = 8.0 + 24.0;
constexpr double kMegabyte = 1024.0 * 1024.0;

}  // namespace

RunCostEstimate estimate_run_cost(const SimulationSettings& settings, long dof, long state_count,
                                  long signal_count, double engine_step) {
  RunCostEstimate estimate;
  const double horizon = settings.horizon;
  const bool sampled = settings.mode == SimulationMode::kSampledData;
  const double control_updates = sampled ? horizon / settings.control_period : 0.0;
  estimate.log_samples = std::floor(horizon / settings.log_period) + 1.0;
  switch (settings.integrator) {
    case IntegratorType::kRk4:
      estimate.steps = horizon / settings.dt + control_updates;
      break;
    case IntegratorType::kEngine:
      estimate.steps = (engine_step > 0.0 ? horizon / engine_step : 0.0) + control_updates;
      break;
    case IntegratorType::kDopri5:
      estimate.steps = estimate.log_samples + control_updates;
      break;
  }
  // t, then q, dq, qd, dqd, e, u and u_cmd per joint, the controller's states and signals.
  const double columns = 1.0 + 7.0 * static_cast<double>(dof) + static_cast<double>(state_count) +
                         static_cast<double>(signal_count);
  estimate.log_bytes = estimate.log_samples * columns * kBytesPerLoggedNumber;
  return estimate;
}

const ParameterSchema& run_limits_schema() {
  static const RunLimits kDefaults;
  static const ParameterSchema kSchema =
      ParameterSchema()
          .number("max_steps_per_run", kDefaults.max_steps, Range::greater_than(0.0), "steps",
                  "most integrator steps and control updates one run may take (horizon / dt "
                  "for RK4); --max-steps overrides it")
          .number("max_log_megabytes_per_run", kDefaults.max_log_megabytes,
                  Range::greater_than(0.0), "MiB",
                  "most memory the time series of one run may take (samples x columns x 32 "
                  "bytes); --max-log-mb overrides it");
  return kSchema;
}

RunLimits resolve_run_limits(const nlohmann::json& resolved, double max_steps_option,
                             double max_log_megabytes_option) {
  RunLimits limits;
  limits.max_steps =
      max_steps_option > 0.0 ? max_steps_option : resolved.at("max_steps_per_run").get<double>();
  limits.max_log_megabytes = max_log_megabytes_option > 0.0
                                 ? max_log_megabytes_option
                                 : resolved.at("max_log_megabytes_per_run").get<double>();
  return limits;
}

void require_within_limits(const RunCostEstimate& estimate, const RunLimits& limits,
                           const std::string& run_id, const std::string& json_path) {
  if (!(estimate.steps <= limits.max_steps)) {
    throw InputError("", json_path,
                     fmt::format("run {} would take about {:.3g} integrator steps and control "
                                 "updates, more than the limit of {}; allowed: a longer "
                                 "integrator.dt or a shorter horizon, or raise the limit "
                                 "(\"limits\": {{\"max_steps_per_run\": N}} or --max-steps N)",
                                 run_id, estimate.steps, format_number(limits.max_steps)));
  }
  const double megabytes = estimate.log_bytes / kMegabyte;
  if (!(megabytes <= limits.max_log_megabytes)) {
    throw InputError("", json_path,
                     fmt::format("run {} would log about {:.3g} samples ({:.4g} MiB), more than "
                                 "the limit of {} MiB; allowed: a longer log_period or a "
                                 "shorter horizon, or raise the limit (\"limits\": "
                                 "{{\"max_log_megabytes_per_run\": N}} or --max-log-mb N)",
                                 run_id, estimate.log_samples, megabytes,
                                 format_number(limits.max_log_megabytes)));
  }
}

}  // namespace ctrlbench
