// The keys a suite file may hold, object by object: the parser rejects any other key, and the
// JSON schema (core/io/suite_schema.hpp) is built from the same lists, so the two cannot drift.
#pragma once

#include <string>
#include <vector>

#include "core/io/parameter_schema.hpp"

namespace ctrlbench::suite_keys {

inline const std::vector<std::string> kSuite = {"name", "description", "plugins", "defaults",
                                                "runs", "sweeps",      "limits"};
inline const std::vector<std::string> kRun = {
    "id",          "description",   "plant",          "controller", "reference",
    "disturbance", "initial_state", "horizon",        "mode",       "control_period",
    "integrator",  "log_period",    "metrics",        "divergence", "actuator",
    "sensing",     "group",         "wall_time_limit"};
inline const std::vector<std::string> kComponent = {"type", "params"};
inline const std::vector<std::string> kPlant = {"type",    "nominal_type", "true",
                                                "nominal", "friction",     "payload"};
inline const std::vector<std::string> kInitialState = {"q", "dq"};
inline const std::vector<std::string> kIntegrator = {"type", "dt", "abs_tol", "rel_tol"};
inline const std::vector<std::string> kMetrics = {"settling_bands", "steady_window_start"};
inline const std::vector<std::string> kDivergence = {"max_state_norm"};
inline const std::vector<std::string> kActuator = {"torque_limit", "rate_limit"};
inline const std::vector<std::string> kSweep = {"id",   "description", "group",    "run",
                                                "grid", "random",      "group_by", "timeseries"};
inline const std::vector<std::string> kGridAxis = {"path", "values", "labels"};
inline const std::vector<std::string> kRandom = {"count", "seed", "axes"};
inline const std::vector<std::string> kRandomAxis = {"path", "distribution", "low",  "high",
                                                     "mean", "std",          "apply"};

/// The parameters of a run's "sensing" object.
const ParameterSchema& sensing();

}  // namespace ctrlbench::suite_keys
