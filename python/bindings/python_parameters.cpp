#include "python/bindings/python_parameters.hpp"

#include <algorithm>
#include <optional>
#include <set>
#include <stdexcept>

#include <fmt/format.h>

#include "core/params/identifier.hpp"

namespace ctrlbench::python {

namespace {

using Json = nlohmann::json;

const std::set<std::string> kKinds = {"number", "integer",      "boolean",
                                      "choice", "joint_vector", "number_list"};

Range declared_range(const Json& entry, const std::string& where) {
  Range range;
  const auto bound = [&](const char* key) -> std::optional<double> {
    if (!entry.contains(key) || entry.at(key).is_null()) return std::nullopt;
    if (!entry.at(key).is_number()) {
      throw std::invalid_argument(fmt::format("{}: {} must be a number", where, key));
    }
    return entry.at(key).get<double>();
  };
  const auto greater_than = bound("greater_than");
  const auto at_least = bound("at_least");
  const auto less_than = bound("less_than");
  const auto at_most = bound("at_most");
  if (greater_than && at_least) {
    throw std::invalid_argument(fmt::format("{}: give greater_than or at_least, not both", where));
  }
  if (less_than && at_most) {
    throw std::invalid_argument(fmt::format("{}: give less_than or at_most, not both", where));
  }
  if (greater_than) range.lower = *greater_than;
  if (at_least) {
    range.lower = *at_least;
    range.lower_open = false;
  }
  if (less_than) range.upper = *less_than;
  if (at_most) {
    range.upper = *at_most;
    range.upper_open = false;
  }
  return range;
}

}  // namespace

ParameterSchema parameter_schema_from_declaration(const Json& declaration) {
  if (!declaration.is_array()) {
    throw std::invalid_argument("parameters must be a list of ctrlbench.Parameter entries");
  }
  ParameterSchema schema;
  std::set<std::string> names;
  for (const Json& entry : declaration) {
    const std::string name = entry.value("name", "");
    const std::string where = fmt::format("parameter '{}'", name);
    if (const std::string problem = name_problem(name); !problem.empty()) {
      throw std::invalid_argument(fmt::format("{}: {}", where, problem));
    }
    if (!names.insert(name).second) {
      throw std::invalid_argument(fmt::format("{}: declared twice", where));
    }
    const std::string kind = entry.value("kind", "");
    if (kKinds.count(kind) == 0) {
      throw std::invalid_argument(fmt::format(
          "{}: kind '{}'; allowed: number, integer, boolean, choice, joint_vector, number_list",
          where, kind));
    }
    const Json value = entry.value("default", Json());
    const std::string unit = entry.value("unit", "");
    const std::string description = entry.value("description", "");
    const Range range = declared_range(entry, where);
    const auto require_default = [&](bool ok, const char* what) {
      if (!ok) throw std::invalid_argument(fmt::format("{}: the default must be {}", where, what));
    };
    const auto require_in_range = [&](double x) {
      if (!range.contains(x)) {
        throw std::invalid_argument(fmt::format("{}: the default {} is outside {}", where,
                                                format_number(x), range.describe(name)));
      }
    };
    if (kind == "number") {
      require_default(value.is_number(), "a number");
      require_in_range(value.get<double>());
      schema.number(name, value.get<double>(), range, unit, description);
    } else if (kind == "integer") {
      require_default(value.is_number_integer(), "an integer");
      require_in_range(value.get<double>());
      schema.integer(name, value.get<long long>(), range, description);
    } else if (kind == "boolean") {
      require_default(value.is_boolean(), "true or false");
      schema.boolean(name, value.get<bool>(), description);
    } else if (kind == "choice") {
      const auto choices = entry.value("choices", std::vector<std::string>());
      require_default(value.is_string() && std::find(choices.begin(), choices.end(),
                                                     value.get<std::string>()) != choices.end(),
                      "one of the choices");
      schema.choice(name, value.get<std::string>(), choices, description);
    } else {
      // A joint vector's default is one number for every joint or a list; a number list's a list.
      const bool list =
          value.is_array() && !value.empty() &&
          std::all_of(value.begin(), value.end(), [](const Json& x) { return x.is_number(); });
      if (kind == "joint_vector") {
        require_default(value.is_number() || list, "a number or a list of numbers");
      } else {
        require_default(list, "a list of numbers");
      }
      for (const Json& x : value.is_array() ? value : Json::array({value})) {
        require_in_range(x.get<double>());
      }
      if (kind == "joint_vector") {
        schema.joint_vector(name, value, range, unit, description);
      } else {
        schema.number_list(name, value.get<std::vector<double>>(), range, 0, unit, description);
      }
    }
  }
  return schema;
}

}  // namespace ctrlbench::python
