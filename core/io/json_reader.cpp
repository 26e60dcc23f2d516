#include "core/io/json_reader.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/io/json_path.hpp"
#include "core/io/nearest_name.hpp"

namespace ctrlbench {

nlohmann::json parse_json_text(const std::string& text, const std::string& file) {
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& error) {
    // A syntax error, or a number too large for a double (out_of_range.406). nlohmann's message
    // starts with "[json.exception.parse_error.101] ": keep what follows.
    std::string what = error.what();
    const auto bracket = what.find("] ");
    if (bracket != std::string::npos) what = what.substr(bracket + 2);
    throw InputError(file, "", "malformed JSON: " + what);
  }
}

std::string json_type_name(const nlohmann::json& value) {
  switch (value.type()) {
    case nlohmann::json::value_t::null:
      return "null";
    case nlohmann::json::value_t::object:
      return "object";
    case nlohmann::json::value_t::array:
      return "array";
    case nlohmann::json::value_t::string:
      return "string";
    case nlohmann::json::value_t::boolean:
      return "boolean";
    case nlohmann::json::value_t::number_integer:
    case nlohmann::json::value_t::number_unsigned:
    case nlohmann::json::value_t::number_float:
      return "number";
    default:
      return "binary";
  }
}

void require_object(const nlohmann::json& value, const std::string& path) {
  if (!value.is_object()) {
    throw InputError("", path, "expected an object, got " + json_type_name(value));
  }
}

void reject_unknown_keys(const nlohmann::json& object, const std::string& path,
                         const std::vector<std::string>& allowed) {
  for (const auto& [key, value] : object.items()) {
    if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;
    throw InputError("", member_path(path, key),
                     "unknown key '" + key + "'" + did_you_mean(key, allowed) +
                         "; allowed keys: " + join_names(allowed));
  }
}

const nlohmann::json& require_member(const nlohmann::json& object, const std::string& path,
                                     const std::string& key) {
  const auto it = object.find(key);
  if (it == object.end()) throw InputError("", path, "missing required key '" + key + "'");
  return *it;
}

double read_number(const nlohmann::json& value, const std::string& path, const Range& range,
                   std::string_view name) {
  if (!value.is_number()) {
    throw InputError("", path,
                     fmt::format("expected a number ({}), got {}", range.describe(name),
                                 json_type_name(value) +
                                     (value.is_string() ? " \"" + value.get<std::string>() + "\""
                                                        : std::string())));
  }
  const double x = value.get<double>();
  if (!range.contains(x)) {
    throw InputError("", path,
                     fmt::format("{} = {} is out of range; allowed: {}", name, format_number(x),
                                 range.describe(name)));
  }
  return x;
}

long long read_integer(const nlohmann::json& value, const std::string& path, const Range& range,
                       std::string_view name) {
  const double x = read_number(value, path, range, name);
  if (!value.is_number_integer() && !value.is_number_unsigned() && std::floor(x) != x) {
    throw InputError("", path,
                     fmt::format("{} = {} must be a whole number", name, format_number(x)));
  }
  return static_cast<long long>(x);
}

bool read_boolean(const nlohmann::json& value, const std::string& path) {
  if (!value.is_boolean()) {
    throw InputError("", path, "expected true or false, got " + json_type_name(value));
  }
  return value.get<bool>();
}

std::string read_string(const nlohmann::json& value, const std::string& path) {
  if (!value.is_string()) {
    throw InputError("", path, "expected a string, got " + json_type_name(value));
  }
  return value.get<std::string>();
}

std::size_t read_choice(const nlohmann::json& value, const std::string& path,
                        const std::vector<std::string>& choices) {
  const std::string s = read_string(value, path);
  const auto it = std::find(choices.begin(), choices.end(), s);
  if (it == choices.end()) {
    throw InputError("", path,
                     fmt::format("'{}' is not an allowed value{}; allowed: {}", s,
                                 did_you_mean(s, choices), join_names(choices)));
  }
  return static_cast<std::size_t>(it - choices.begin());
}

std::vector<double> read_number_list(const nlohmann::json& value, const std::string& path,
                                     const Range& range, std::string_view name,
                                     std::size_t expected_size) {
  if (value.is_number()) {  // one number for every entry
    return std::vector<double>(std::max<std::size_t>(expected_size, 1),
                               read_number(value, path, range, name));
  }
  if (!value.is_array()) {
    throw InputError("", path, "expected an array of numbers, got " + json_type_name(value));
  }
  if (expected_size > 0 && value.size() != expected_size) {
    throw InputError(
        "", path,
        fmt::format("expected {} numbers (one per joint), got {}", expected_size, value.size()));
  }
  if (value.empty()) throw InputError("", path, "expected a non-empty array of numbers");
  std::vector<double> out;
  out.reserve(value.size());
  for (std::size_t i = 0; i < value.size(); ++i) {
    out.push_back(read_number(value[i], element_path(path, i), range, name));
  }
  return out;
}

Vector read_vector(const nlohmann::json& value, const std::string& path, const Range& range,
                   std::string_view name, std::size_t expected_size) {
  const auto list = read_number_list(value, path, range, name, expected_size);
  return Eigen::Map<const Vector>(list.data(), static_cast<Eigen::Index>(list.size()));
}

}  // namespace ctrlbench
