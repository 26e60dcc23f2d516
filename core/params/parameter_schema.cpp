#include "core/params/parameter_schema.hpp"

#include <algorithm>
#include <stdexcept>

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/json/json_path.hpp"
#include "core/json/json_reader.hpp"
#include "core/params/value_reader.hpp"
#include "core/support/nearest_name.hpp"

namespace ctrlbench {

std::string parameter_type_name(ParameterType type) {
  switch (type) {
    case ParameterType::kNumber:
      return "number";
    case ParameterType::kInteger:
      return "integer";
    case ParameterType::kBoolean:
      return "boolean";
    case ParameterType::kString:
      return "string";
    case ParameterType::kNumberList:
      return "number list";
    case ParameterType::kObjectList:
      return "object list";
  }
  return "unknown";
}

namespace {

ParameterSpec make_spec(std::string name, ParameterType type, nlohmann::json default_value,
                        Range range, std::string unit, std::string description) {
  ParameterSpec spec;
  spec.name = std::move(name);
  spec.type = type;
  spec.default_value = std::move(default_value);
  spec.range = range;
  spec.unit = std::move(unit);
  spec.description = std::move(description);
  return spec;
}

}  // namespace

ParameterSpec& ParameterSchema::add(ParameterSpec spec) {
  const bool duplicate = std::any_of(specs_.begin(), specs_.end(),
                                     [&](const ParameterSpec& s) { return s.name == spec.name; });
  if (duplicate) throw std::logic_error("parameter declared twice: " + spec.name);
  specs_.push_back(std::move(spec));
  return specs_.back();
}

ParameterSchema& ParameterSchema::number(std::string name, double default_value, Range range,
                                         std::string unit, std::string description) {
  add(make_spec(std::move(name), ParameterType::kNumber, default_value, range, std::move(unit),
                std::move(description)));
  return *this;
}

ParameterSchema& ParameterSchema::integer(std::string name, long long default_value, Range range,
                                          std::string description) {
  add(make_spec(std::move(name), ParameterType::kInteger, default_value, range, "",
                std::move(description)));
  return *this;
}

ParameterSchema& ParameterSchema::boolean(std::string name, bool default_value,
                                          std::string description) {
  add(make_spec(std::move(name), ParameterType::kBoolean, default_value, Range::any(), "",
                std::move(description)));
  return *this;
}

ParameterSchema& ParameterSchema::text(std::string name, nlohmann::json default_value,
                                       std::string description) {
  add(make_spec(std::move(name), ParameterType::kString, std::move(default_value), Range::any(), "",
                std::move(description)));
  return *this;
}

ParameterSchema& ParameterSchema::choice(std::string name, std::string default_value,
                                         std::vector<std::string> choices,
                                         std::string description) {
  add(make_spec(std::move(name), ParameterType::kString, std::move(default_value), Range::any(), "",
                std::move(description)))
      .choices = std::move(choices);
  return *this;
}

ParameterSchema& ParameterSchema::number_list(std::string name,
                                              const std::vector<double>& default_value, Range range,
                                              std::size_t list_size, std::string unit,
                                              std::string description) {
  add(make_spec(std::move(name), ParameterType::kNumberList, default_value, range, std::move(unit),
                std::move(description)))
      .list_size = list_size;
  return *this;
}

ParameterSchema& ParameterSchema::joint_vector(std::string name, nlohmann::json default_value,
                                               Range range, std::string unit,
                                               std::string description) {
  add(make_spec(std::move(name), ParameterType::kNumberList, std::move(default_value), range,
                std::move(unit), std::move(description)))
      .list_size_is_dof = true;
  return *this;
}

ParameterSchema& ParameterSchema::optional_joint_vector(std::string name, Range range,
                                                        std::string unit, std::string description) {
  ParameterSpec& spec = add(make_spec(std::move(name), ParameterType::kNumberList, nullptr, range,
                                      std::move(unit), std::move(description)));
  spec.list_size_is_dof = true;
  spec.optional = true;
  return *this;
}

ParameterSchema& ParameterSchema::optional_number(std::string name, Range range, std::string unit,
                                                  std::string description) {
  add(make_spec(std::move(name), ParameterType::kNumber, nullptr, range, std::move(unit),
                std::move(description)))
      .optional = true;
  return *this;
}

ParameterSchema& ParameterSchema::optional_integer(std::string name, Range range,
                                                   std::string description) {
  add(make_spec(std::move(name), ParameterType::kInteger, nullptr, range, "",
                std::move(description)))
      .optional = true;
  return *this;
}

ParameterSchema& ParameterSchema::required_number(std::string name, Range range, std::string unit,
                                                  std::string description) {
  add(make_spec(std::move(name), ParameterType::kNumber, nullptr, range, std::move(unit),
                std::move(description)));
  return *this;
}

ParameterSchema& ParameterSchema::at_most(std::size_t max_items) {
  if (specs_.empty() || specs_.back().type != ParameterType::kNumberList) {
    throw std::logic_error("at_most() follows a number list");
  }
  specs_.back().max_list_size = max_items;
  return *this;
}

ParameterSchema& ParameterSchema::object_list(std::string name, nlohmann::json default_value,
                                              ParameterSchema element, std::string description) {
  ParameterSpec& spec =
      add(make_spec(std::move(name), ParameterType::kObjectList, std::move(default_value),
                    Range::any(), "", std::move(description)));
  spec.element_schema = std::make_shared<const ParameterSchema>(std::move(element));
  return *this;
}

ParameterSchema& ParameterSchema::include(const ParameterSchema& other) {
  for (const auto& spec : other.specs_) add(spec);
  return *this;
}

std::vector<std::string> ParameterSchema::names() const {
  std::vector<std::string> out;
  out.reserve(specs_.size());
  for (const auto& spec : specs_) out.push_back(spec.name);
  return out;
}

namespace {

nlohmann::json resolve_value(const ParameterSpec& spec, const nlohmann::json& value,
                             const std::string& path, std::size_t dof) {
  switch (spec.type) {
    case ParameterType::kNumber:
      return read_number(value, path, spec.range, spec.name);
    case ParameterType::kInteger:
      return read_integer(value, path, spec.range, spec.name);
    case ParameterType::kBoolean:
      return read_boolean(value, path);
    case ParameterType::kString:
      if (spec.choices.empty()) return read_string(value, path);
      return spec.choices[read_choice(value, path, spec.choices)];
    case ParameterType::kNumberList: {
      if (spec.max_list_size > 0 && value.is_array() && value.size() > spec.max_list_size) {
        throw InputError(
            "", path,
            fmt::format("{} values; allowed: at most {}", value.size(), spec.max_list_size));
      }
      const std::size_t size = spec.list_size_is_dof ? dof : spec.list_size;
      return read_number_list(value, path, spec.range, spec.name, size);
    }
    case ParameterType::kObjectList: {
      if (!value.is_array()) {
        throw InputError("", path, "expected an array of objects, got " + json_type_name(value));
      }
      nlohmann::json list = nlohmann::json::array();
      for (std::size_t i = 0; i < value.size(); ++i) {
        list.push_back(spec.element_schema->resolve(value[i], element_path(path, i), dof));
      }
      return list;
    }
  }
  throw std::logic_error("unhandled parameter type");
}

}  // namespace

nlohmann::json ParameterSchema::resolve(const nlohmann::json& given, const std::string& path,
                                        std::size_t dof) const {
  const nlohmann::json empty = nlohmann::json::object();
  const nlohmann::json& object = given.is_null() ? empty : given;
  require_object(object, path);
  reject_unknown_keys(object, path, names());
  nlohmann::json resolved = nlohmann::json::object();
  for (const auto& spec : specs_) {
    const std::string key_path = member_path(path, spec.name);
    const auto it = object.find(spec.name);
    const bool given_here = it != object.end() && !(spec.optional && it->is_null());
    if (given_here) {
      resolved[spec.name] = resolve_value(spec, *it, key_path, dof);
    } else if (spec.optional) {
      resolved[spec.name] = nullptr;
    } else if (spec.default_value.is_null()) {
      throw InputError("", path, "missing required key '" + spec.name + "'");
    } else {
      // Defaults pass through the same checks, so a per-joint scalar default is expanded to dof.
      resolved[spec.name] = resolve_value(spec, spec.default_value, key_path, dof);
    }
  }
  return resolved;
}

nlohmann::json ParameterSchema::describe() const {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& spec : specs_) {
    nlohmann::json entry = {{"name", spec.name},
                            {"type", parameter_type_name(spec.type)},
                            {"default", spec.default_value},
                            {"description", spec.description}};
    if (spec.type == ParameterType::kNumber || spec.type == ParameterType::kInteger ||
        spec.type == ParameterType::kNumberList) {
      entry["range"] = spec.range.describe(spec.name);
    }
    if (!spec.choices.empty()) entry["choices"] = spec.choices;
    if (spec.list_size_is_dof) entry["length"] = "dof";
    if (spec.list_size > 0) entry["length"] = spec.list_size;
    if (spec.max_list_size > 0) entry["max_length"] = spec.max_list_size;
    if (spec.optional) entry["optional"] = true;
    if (!spec.unit.empty()) entry["unit"] = spec.unit;
    if (spec.element_schema) entry["element"] = spec.element_schema->describe();
    out.push_back(std::move(entry));
  }
  return out;
}

}  // namespace ctrlbench
