// The keys of a suite's "falsify" section, and its search settings declared with the mechanism
// of a run's settings (core/params/parameter_binding.hpp): the reader
// (falsification/falsify_definition.cpp) resolves the "search" object against the declaration,
// and falsify_json_schema() writes the JSON Schema of the whole section from the same lists and
// declarations, which `ctrlbench schema` prints into docs/suite.schema.json.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/params/parameter_binding.hpp"
#include "falsification/falsify_definition.hpp"

namespace ctrlbench::falsify_settings {

/// The keys of a section object.
inline const std::vector<std::string> kSectionKeys = {"id",          "description",   "sweep",
                                                      "controllers", "requirements",  "axes",
                                                      "search",      "early_stopping"};

/// The keys of a requirement: {metric, and one of at_most, at_least, at_most_per_joint}.
inline const std::vector<std::string> kRequirementKeys = {"metric", "at_most", "at_least",
                                                          "at_most_per_joint"};

/// The value of "at_most" that names the controller's own declared settling bound.
inline constexpr const char* kDeclaredBound = "declared_bound";

/// A section's "search" object. One rule ties two keys: global_evaluations +
/// local_evaluations >= 1, checked by the reader.
const ParameterBinding<SearchSettings>& search();

/// The JSON Schema of a suite's "falsify": one section, or an array of sections with ids.
nlohmann::json falsify_json_schema();

}  // namespace ctrlbench::falsify_settings
