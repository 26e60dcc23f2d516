#include "falsification/falsify_settings.hpp"

#include <map>

#include "core/params/identifier.hpp"
#include "core/params/json_schema.hpp"
#include "core/params/range.hpp"
#include "core/sweep/sweep_keys.hpp"

namespace ctrlbench::falsify_settings {

namespace {

using Json = nlohmann::json;

const Range kEvaluations = Range::closed(0, static_cast<double>(kMaxSearchEvaluations));

Json described(Json schema, const char* description) {
  schema["description"] = description;
  return schema;
}

/// A requirement: {metric, at_most (a bound, or "declared_bound"), at_least or
/// at_most_per_joint}.
Json requirement_schema() {
  const Json positive = number_schema(Range::greater_than(0.0));
  const std::map<std::string, Json> properties = {
      {"metric", string_schema("a metric column, as `ctrlbench table --metrics` names it")},
      {"at_most",
       described({{"oneOf", {positive, {{"const", kDeclaredBound}}}}},
                 "the bound the metric must not exceed, or \"declared_bound\": the controller's "
                 "own settling bound [s], for a settling-time metric")},
      {"at_least", described(positive, "the bound the metric must not fall below")},
      {"at_most_per_joint",
       described({{"type", "array"}, {"items", positive}, {"minItems", 1}},
                 "one limit per joint; the requirement bounds max_i value_i / limit_i by 1")}};
  Json out = closed_object_schema(kRequirementKeys, properties);
  out["required"] = {"metric"};
  out["oneOf"] = {{{"required", {"at_most"}}},
                  {{"required", {"at_least"}}},
                  {{"required", {"at_most_per_joint"}}}};
  return out;
}

/// A search axis: a sweep's random axis whose distribution is uniform (the default) or
/// log-uniform, so that it spans a box.
Json axis_schema() {
  Json properties = Json::object();
  for (const auto& key : sweep_keys::kRandomAxis) properties[key] = Json::object();
  properties["path"] = string_schema("a sweep axis path, as \"initial_state.q[0]\"");
  properties["distribution"] = {{"enum", {"uniform", "log-uniform"}},
                                {"description",
                                 "default uniform; log-uniform: searched on the "
                                 "log of the value"}};
  properties["low"] = number_schema(Range::any());
  properties["high"] = number_schema(Range::any());
  properties["apply"] = {{"enum", {"set", "add", "scale"}},
                         {"description", "set the value, add it, or scale the run's; default set"}};
  properties.erase("mean");
  properties.erase("std");
  return {{"type", "object"},
          {"properties", properties},
          {"additionalProperties", false},
          {"required", {"path", "low", "high"}}};
}

Json section_schema(bool with_id) {
  const std::map<std::string, Json> properties = {
      {"id", name_schema(kNamePattern,
                         "names the section in falsified.json; required in an "
                         "array")},
      {"description", string_schema("free text")},
      {"sweep", string_schema("the id of the sweep whose grid points give each controller's "
                              "nominal run, and whose random axes are the default box")},
      {"controllers", described({{"type", "array"},
                                 {"items", string_schema("a controller type of the sweep")},
                                 {"minItems", 1}},
                                "the controllers searched; default every one of the sweep")},
      {"requirements",
       described({{"oneOf",
                   {requirement_schema(),
                    {{"type", "array"}, {"items", requirement_schema()}, {"minItems", 1}}}}},
                 "what every run must meet; each is searched on its own")},
      {"axes", described({{"type", "array"}, {"items", axis_schema()}, {"minItems", 1}},
                         "the search box; default the sweep's random axes")},
      {"search", object_schema(search().schema())},
      {"early_stopping",
       described({{"type", "boolean"}},
                 "end a search at its first violation, and the run that shows it as soon as "
                 "the requirement breaks; default true")}};
  Json out = closed_object_schema(kSectionKeys, properties);
  Json required = {"sweep", "requirements"};
  if (with_id) required.push_back("id");
  out["required"] = required;
  return out;
}

}  // namespace

const ParameterBinding<SearchSettings>& search() {
  using S = SearchSettings;
  static const auto kBinding =
      ParameterBinding<S>()
          .choice("global", &S::global, kFalsifyGlobalNames, FalsifyGlobal::kCrs2,
                  "NLopt's global method")
          .integer("global_evaluations", &S::global_evaluations, 200, kEvaluations,
                   "runs the global stage may make")
          .choice("local", &S::local, kFalsifyLocalNames, FalsifyLocal::kBobyqa,
                  "NLopt's local method, from the global stage's worst case")
          .integer("local_evaluations", &S::local_evaluations, 50, kEvaluations,
                   "runs the local stage may make")
          .integer("seed", &S::seed, 1, Range::closed(0, 9007199254740992.0),
                   "seed of NLopt's random numbers and of the random baseline")
          .integer("replicates", &S::replicates, 1,
                   Range::closed(1, static_cast<double>(kMaxSearchReplicates)),
                   "search this many times, from seeds seed, seed + 1, ...")
          .boolean("random_baseline", &S::random_baseline, true,
                   "also run as many uniformly random cases of the box, from the same seed");
  return kBinding;
}

Json falsify_json_schema() {
  const Json one = section_schema(false);
  return {{"oneOf", {one, {{"type", "array"}, {"items", section_schema(true)}, {"minItems", 1}}}},
          {"description",
           "claims to search a counterexample for with `ctrlbench falsify` "
           "(docs/falsification.md)"}};
}

}  // namespace ctrlbench::falsify_settings
