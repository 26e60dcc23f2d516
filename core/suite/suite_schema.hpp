// The JSON Schema of suite files (draft 2020-12), published as docs/suite.schema.json: built from
// the key lists the parser uses (core/suite/suite_keys.hpp) and from the parameter schemas of every
// registered controller, plant, reference and disturbance, so it says what the parser accepts.
// It checks each object as written; ctrlbench also checks every run merged over "defaults", and
// the cross-key rules (a step that divides the log period, a DOF that matches the plant).
#pragma once

#include <nlohmann/json.hpp>

namespace ctrlbench {

/// \brief The schema; throws std::logic_error for a suite key without a schema entry.
/// `tuning` and `falsify` are the schemas of the "tuning" and "falsify" sections, which the
/// tuner and the falsifier above this layer declare (tuning/tuning_settings.hpp,
/// falsification/falsify_settings.hpp); null: an object or an array, unchecked.
nlohmann::json suite_json_schema(const nlohmann::json& tuning = nullptr,
                                 const nlohmann::json& falsify = nullptr);

}  // namespace ctrlbench
