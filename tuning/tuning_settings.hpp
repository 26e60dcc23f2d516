// The keys of a suite's "tuning" section, declared once with the mechanism of a run's settings
// (core/params/parameter_binding.hpp): the optimizer, a budget front's settings, a free
// parameter's search range and an objective term. The reader (tuning_definition.cpp) resolves
// those objects against these declarations, so their errors, defaults and ranges are the
// declarations', and tuning_json_schema() writes the JSON Schema of the whole section from the
// same declarations, which `ctrlbench schema` prints into docs/suite.schema.json.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/params/parameter_binding.hpp"
#include "tuning/tuning_definition.hpp"

namespace ctrlbench::tuning_settings {

/// The keys of a section object.
inline const std::vector<std::string> kSectionKeys = {
    "id",     "description",       "training",  "test",           "controllers", "objective",
    "budget", "unsettled_penalty", "optimizer", "early_stopping", "front",       "certify",
    "robust", "variant_of"};

/// The keys of a section's "certify" and "robust" objects.
inline const std::vector<std::string> kCertifyKeys = {"search", "confidence"};
inline const std::vector<std::string> kRobustKeys = {"rounds"};

/// The keys of a budget: {metric, aggregate, at_most or at_most_per_joint}.
inline const std::vector<std::string> kBudgetKeys = {"metric", "aggregate", "at_most",
                                                     "at_most_per_joint"};

/// The most candidates one controller's tuning may evaluate: each is a run of every training
/// case, so a typo in a count should not start a month of computing.
inline constexpr long long kMaxEvaluations = 100000;

/// Points of one front: enough for a curve, few enough that a typo cannot start a month of
/// tuning.
inline constexpr std::size_t kMaxFrontPoints = 32;

/// A section's "optimizer" object. One rule ties two keys: global_evaluations +
/// local_evaluations >= 1, checked by the reader.
const ParameterBinding<OptimizerSettings>& optimizer();

/// A section's "front" object, for a budget whose at_most is an array of bounds.
struct FrontSettings {
  bool warm_start = true;
  /// A warm point's evaluations; none: a quarter of the optimizer's global ones, and all of
  /// its local ones.
  std::optional<long long> global_evaluations;
  std::optional<long long> local_evaluations;
};
const ParameterBinding<FrontSettings>& front();

/// One free parameter of a controller: {name, low, high, scale}. What the name may be, and the
/// bounds within the parameter's own range, depend on the controller: checked by the reader.
const ParameterBinding<FreeParameter>& free_parameter();

/// An objective term as written: {metric, aggregate, weight}.
struct ObjectiveTerm {
  std::string metric;
  CaseAggregate aggregate = CaseAggregate::kMean;
  double weight = 1.0;
};
const ParameterBinding<ObjectiveTerm>& objective_term();

/// The JSON Schema of a suite's "tuning": one section, or an array of sections with ids.
nlohmann::json tuning_json_schema();

}  // namespace ctrlbench::tuning_settings
