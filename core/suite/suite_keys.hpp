// The keys a suite file may hold, object by object: the parser rejects any other key, and the
// JSON schema (core/suite/suite_schema.hpp) is built from the same lists, so the two cannot drift.
// A sweep's keys live with the sweep (core/sweep/sweep_keys.hpp), which reads them itself.
#pragma once

#include <string>
#include <vector>

#include "core/suite/run_settings.hpp"
#include "core/sweep/sweep_keys.hpp"

namespace ctrlbench::suite_keys {

using sweep_keys::kGridAxis;
using sweep_keys::kPaired;
using sweep_keys::kRandom;
using sweep_keys::kRandomAxis;
using sweep_keys::kSweep;

inline const std::vector<std::string> kSuite = {"name",    "description", "plugins", "defaults",
                                                "runs",    "sweeps",      "limits",  "tuning",
                                                "falsify", "tuned"};
/// The keys of a run that are not settings: what it is and what it simulates.
inline const std::vector<std::string> kRunStructure = {"id",          "description",  "group",
                                                       "plant",       "controller",   "reference",
                                                       "disturbance", "initial_state"};
/// The run's settings objects, each declared in core/suite/run_settings.hpp.
inline const std::vector<std::string> kRunSettingsObjects = {"integrator", "metrics", "divergence",
                                                             "actuator", "sensing"};
inline const std::vector<std::string> kComponent = {"type", "params"};
inline const std::vector<std::string> kPlant = {"type",    "nominal_type", "true",
                                                "nominal", "friction",     "payload"};
inline const std::vector<std::string> kInitialState = {"q", "dq"};
/// Every key of a run object: its structure, the settings keys of run_settings::timing() that
/// sit on the run itself, and its settings objects.
inline std::vector<std::string> run_keys() {
  std::vector<std::string> keys = kRunStructure;
  for (const std::string& key : run_settings::timing().schema().names()) keys.push_back(key);
  keys.insert(keys.end(), kRunSettingsObjects.begin(), kRunSettingsObjects.end());
  return keys;
}

}  // namespace ctrlbench::suite_keys
