#include "core/suite/suite_schema.hpp"

#include <map>
#include <stdexcept>

#include "core/control/controller.hpp"
#include "core/model/joint_friction.hpp"
#include "core/model/payload.hpp"
#include "core/model/plant_builder.hpp"
#include "core/params/identifier.hpp"
#include "core/params/json_schema.hpp"
#include "core/scenario/disturbance.hpp"
#include "core/scenario/reference_trajectory.hpp"
#include "core/suite/run_limits.hpp"
#include "core/suite/suite_keys.hpp"
#include "core/sweep/sweep_definition.hpp"

namespace ctrlbench {

namespace {
using Json = nlohmann::json;
}  // namespace

namespace {

Json positive(const char* description) {
  Json out = number_schema(Range::greater_than(0.0));
  out["description"] = description;
  return out;
}

/// One number for every joint, or one per joint.
Json joint_numbers(const Range& range, const char* description) {
  return {{"oneOf",
           {number_schema(range),
            {{"type", "array"}, {"items", number_schema(range)}, {"minItems", 1}}}},
          {"description", description}};
}

/// A closed object of the suite: every key nullable unless told otherwise (a run is a merge patch
/// over "defaults").
Json closed_object(const std::vector<std::string>& keys, const std::map<std::string, Json>& schemas,
                   bool nullable = true) {
  return closed_object_schema(keys, schemas, nullable);
}

/// {type, params} of a registered component kind; params checked per type.
template <typename Product>
Json component_schema(const char* kind) {
  const auto& registry = Registry<Product>::instance();
  Json out = closed_object(suite_keys::kComponent,
                           {{"type", string_schema(kind)},
                            {"params", {{"type", "object"}, {"description", "parameters"}}}});
  Json cases = Json::array();
  for (const auto& name : registry.names()) {
    Json is_type = {{"properties", {{"type", {{"const", name}}}}}};
    is_type["required"] = Json::array({"type"});
    Json params = Json::object();
    params["properties"]["params"] = object_schema(registry.create(name)->schema());
    cases.push_back({{"if", is_type}, {"then", params}});
  }
  out["allOf"] = cases;
  return out;
}

Json plant_schema() {
  const auto& registry = PlantRegistry::instance();
  Json out = closed_object(
      suite_keys::kPlant,
      {{"type", string_schema("plant kind of the true plant")},
       {"nominal_type",
        string_schema("plant kind of the nominal model; the true plant's by default")},
       {"true", {{"type", "object"}, {"description", "parameters of the true plant"}}},
       {"nominal", {{"type", "object"}, {"description", "parameters of the nominal model"}}},
       {"friction", object_schema(JointFriction::schema())},
       {"payload", object_schema(Payload::schema())}});
  Json cases = Json::array();
  for (const auto& name : registry.names()) {
    const auto builder = registry.create(name);
    Json is_type = {{"properties", {{"type", {{"const", name}}}}}};
    is_type["required"] = Json::array({"type"});
    Json truth = Json::object();
    truth["properties"]["true"] = object_schema(builder->schema(ModelRole::kTruth));
    cases.push_back({{"if", is_type}, {"then", truth}});
    // The nominal model's kind is nominal_type when given, else the true plant's.
    Json named = {{"properties", {{"nominal_type", {{"const", name}}}}}};
    named["required"] = Json::array({"nominal_type"});
    Json no_nominal_type = Json::object();
    no_nominal_type["not"]["required"] = Json::array({"nominal_type"});
    Json inherited = Json::object();
    inherited["allOf"] = Json::array({is_type, no_nominal_type});
    Json is_nominal = Json::object();
    is_nominal["anyOf"] = Json::array({named, inherited});
    Json nominal = Json::object();
    nominal["properties"]["nominal"] = object_schema(builder->schema(ModelRole::kNominal));
    cases.push_back({{"if", is_nominal}, {"then", nominal}});
  }
  out["allOf"] = cases;
  return out;
}

/// The run's own settings keys (horizon, mode, ...), from their declaration.
std::map<std::string, Json> timing_schemas() {
  const Json properties = object_schema(run_settings::timing().schema()).at("properties");
  std::map<std::string, Json> out;
  for (const auto& [key, schema] : properties.items()) out.emplace(key, schema);
  return out;
}

Json run_schema() {
  const Json vector_or_number =
      joint_numbers(Range::any(), "one number for every joint, or one per joint [rad or rad/s]");
  std::map<std::string, Json> schemas = {
      {"id", name_schema(kNamePattern, "run id")},
      {"description", string_schema("free text")},
      {"group", string_schema("runs drawn in the same figures")},
      {"plant", {{"$ref", "#/$defs/plant"}}},
      {"controller", {{"$ref", "#/$defs/controller"}}},
      {"reference", {{"$ref", "#/$defs/reference"}}},
      {"disturbance", {{"$ref", "#/$defs/disturbance"}}},
      {"initial_state", closed_object(suite_keys::kInitialState,
                                      {{"q", vector_or_number}, {"dq", vector_or_number}})},
      {"integrator", object_schema(run_settings::integrator().schema(), true)},
      {"metrics", object_schema(run_settings::metrics().schema(), true)},
      {"divergence", object_schema(run_settings::divergence().schema(), true)},
      {"actuator", object_schema(run_settings::actuator().schema(), true)},
      {"sensing", object_schema(run_settings::sensing().schema())}};
  schemas.merge(timing_schemas());
  return closed_object(suite_keys::run_keys(), schemas);
}

Json sweep_schema() {
  const Json path = {{"type", "string"}, {"minLength", 1}, {"description", "parameter path"}};
  const Json values = {{"type", "array"}, {"minItems", 1}};
  const Json grid_axis = closed_object(
      suite_keys::kGridAxis,
      {{"path", path},
       {"values", values},
       {"labels", {{"type", "array"}, {"items", name_schema(kLabelPattern, "part of a run id")}}}},
      false);
  Json axis = closed_object(suite_keys::kRandomAxis,
                            {{"path", path},
                             {"distribution", {{"enum", names_of(kDistributionNames)}}},
                             {"low", {{"type", "number"}}},
                             {"high", {{"type", "number"}}},
                             {"mean", {{"type", "number"}}},
                             {"std", positive("standard deviation")},
                             {"apply", {{"enum", names_of(kDrawApplicationNames)}}}},
                            false);
  axis["required"] = {"path", "distribution"};
  Json random = closed_object(
      suite_keys::kRandom,
      {{"count", {{"type", "integer"}, {"minimum", 1}}},
       {"seed", {{"type", "integer"}, {"minimum", 0}, {"description", "master seed"}}},
       {"axes", {{"type", "array"}, {"minItems", 1}, {"items", axis}}}},
      false);
  random["required"] = {"count", "seed", "axes"};
  // The template is a run without an id; a grid is a list of axes or {path: [values]}.
  Json no_id = Json::object();
  no_id["not"]["required"] = Json::array({"id"});
  Json sweep_run = Json::object();
  sweep_run["allOf"] = Json::array({Json{{"$ref", "#/$defs/run"}}, no_id});
  Json axes_list = {{"type", "array"}, {"items", grid_axis}};
  Json axes_object = {{"type", "object"}, {"additionalProperties", values}};
  Json grid = Json::object();
  grid["oneOf"] = Json::array({axes_list, axes_object});
  Json sweep = closed_object(
      suite_keys::kSweep,
      {{"id", name_schema(kNamePattern, "sweep id")},
       {"description", string_schema("free text")},
       {"group", string_schema("figure group; the sweep id by default")},
       {"run", sweep_run},
       {"grid", grid},
       {"random", random},
       {"group_by", {{"type", "array"}, {"items", path}}},
       {"timeseries", {{"type", "boolean"}}},
       {"paired",
        closed_object(
            suite_keys::kPaired,
            {{"baseline", string_schema("a controller type of "
                                        "the sweep's grid")},
             {"metrics",
              {{"type", "array"}, {"items", string_schema("a metric name")}, {"minItems", 1}}}},
            false)}},
      false);
  sweep["required"] = {"id"};
  return sweep;
}

}  // namespace

Json suite_json_schema(const Json& tuning, const Json& falsify) {
  Json with_id = Json::object();
  with_id["required"] = Json::array({"id"});
  Json run_with_id = Json::object();
  run_with_id["allOf"] = Json::array({Json{{"$ref", "#/$defs/run"}}, with_id});
  const Json runs = {{"type", "array"}, {"items", run_with_id}};
  Json suite = closed_object(
      suite_keys::kSuite,
      {{"name", name_schema(kNamePattern, "suite name; results/<name> by default")},
       {"description", string_schema("free text")},
       {"plugins", {{"type", "array"}, {"items", {{"type", "string"}}}}},
       {"defaults", {{"$ref", "#/$defs/run"}}},
       {"runs", runs},
       {"sweeps", {{"type", "array"}, {"items", {{"$ref", "#/$defs/sweep"}}}}},
       {"limits", object_schema(run_limits_schema())},
       {"tuning", tuning.is_null()
                      ? Json{{"type", {"object", "array"}},
                             {"description",
                              "free parameters, objective, budget and optimizer of `ctrlbench "
                              "tune` (docs/tuning.md); checked by that command"}}
                      : tuning},
       {"falsify", falsify.is_null()
                       ? Json{{"type", {"object", "array"}},
                              {"description",
                               "requirements, search box and search of `ctrlbench falsify` "
                               "(docs/falsification.md); checked by that command"}}
                       : falsify},
       {"tuned", string_schema("a tuned.json, relative to the suite file, whose gains `ctrlbench "
                               "run` applies as --params does (docs/tuning.md)")}},
      false);
  suite["$schema"] = "https://json-schema.org/draft/2020-12/schema";
  suite["title"] = "ctrlbench suite file";
  suite["description"] =
      "A list of runs and sweeps (docs/suite-format.md). Each object is checked as written; "
      "ctrlbench also checks every run merged over \"defaults\", and the rules that tie keys "
      "together. Generated by `ctrlbench schema`.";
  suite["$defs"] = {{"run", run_schema()},
                    {"sweep", sweep_schema()},
                    {"plant", plant_schema()},
                    {"controller", component_schema<Controller>("controller")},
                    {"reference", component_schema<ReferenceTrajectory>("reference trajectory")},
                    {"disturbance", component_schema<Disturbance>("disturbance")}};
  return suite;
}

}  // namespace ctrlbench
