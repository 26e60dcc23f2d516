#include "core/params/json_schema.hpp"

#include <stdexcept>

#include "core/params/identifier.hpp"

namespace ctrlbench {

namespace {
using Json = nlohmann::json;
}  // namespace

Json number_schema(const Range& range, bool integer) {
  Json out = {{"type", integer ? "integer" : "number"}};
  if (range.bounded_below()) out[range.lower_open ? "exclusiveMinimum" : "minimum"] = range.lower;
  if (range.bounded_above()) out[range.upper_open ? "exclusiveMaximum" : "maximum"] = range.upper;
  return out;
}

namespace {

Json parameter_schema(const ParameterSpec& spec) {
  Json out;
  switch (spec.type) {
    case ParameterType::kNumber:
      out = number_schema(spec.range);
      break;
    case ParameterType::kInteger:
      out = number_schema(spec.range, true);
      break;
    case ParameterType::kBoolean:
      out = {{"type", "boolean"}};
      break;
    case ParameterType::kString:
      out = {{"type", "string"}};
      if (!spec.choices.empty()) out["enum"] = spec.choices;
      break;
    case ParameterType::kNumberList: {
      Json list = {{"type", "array"}, {"items", number_schema(spec.range)}, {"minItems", 1}};
      if (spec.list_size > 0) list["minItems"] = list["maxItems"] = spec.list_size;
      if (spec.max_list_size > 0) list["maxItems"] = spec.max_list_size;
      // A list also takes one number, repeated for every entry.
      out = Json::object();
      out["oneOf"] = Json::array({number_schema(spec.range), list});
      break;
    }
    case ParameterType::kObjectList:
      out = {{"type", "array"},
             {"items", spec.element_schema ? object_schema(*spec.element_schema) : Json::object()}};
      break;
  }
  if (!spec.default_value.is_null()) out["default"] = spec.default_value;
  std::string meaning = spec.description;
  if (!spec.unit.empty()) meaning += " [" + spec.unit + "]";
  if (!meaning.empty()) out["description"] = meaning;
  return out;
}

}  // namespace

Json string_schema(const char* description) {
  return {{"type", "string"}, {"description", description}};
}

Json name_schema(std::string_view pattern, const std::string& description) {
  return {{"type", "string"},
          {"pattern", std::string(pattern)},
          {"minLength", 1},
          {"maxLength", kMaxNameLength},
          {"description", description}};
}

Json object_schema(const ParameterSchema& parameters, bool nullable_members) {
  // No "required": a run's object may take its other keys from "defaults".
  Json properties = Json::object();
  for (const ParameterSpec& spec : parameters.parameters()) {
    Json schema = parameter_schema(spec);
    if (spec.optional || nullable_members) {
      schema = {{"anyOf", Json::array({Json{{"type", "null"}}, schema})}};
    }
    properties[spec.name] = std::move(schema);
  }
  return {{"type", "object"}, {"properties", properties}, {"additionalProperties", false}};
}

Json closed_object_schema(const std::vector<std::string>& keys,
                          const std::map<std::string, Json>& schemas, bool nullable) {
  Json properties = Json::object();
  for (const auto& key : keys) {
    const auto it = schemas.find(key);
    if (it == schemas.end()) throw std::logic_error("schema: no entry for key '" + key + "'");
    if (nullable) {
      properties[key]["anyOf"] = Json::array({Json{{"type", "null"}}, it->second});
    } else {
      properties[key] = it->second;
    }
  }
  return {{"type", "object"}, {"properties", properties}, {"additionalProperties", false}};
}

}  // namespace ctrlbench
