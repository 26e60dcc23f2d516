// Checked reading of JSON values: every failure is an InputError that names the JSON path, the
// expected type and the allowed range. The file name is added by whoever knows it.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace ctrlbench {

/// \brief JSON type name as a user reads it ("number", "array", ...).
std::string json_type_name(const nlohmann::json& value);

/// The deepest nesting of arrays and objects a JSON file may have. Suites and reports need fewer
/// than 10 levels; the limit keeps every recursive walk of a document (merge_patch, the
/// destructor, dump) far from the end of the stack.
inline constexpr int kMaxJsonDepth = 64;

/// \brief The JSON document in `text`, read from `file`. Throws InputError naming the file, the
/// line and what is malformed: a syntax error, a number too large for a double, or nesting
/// deeper than kMaxJsonDepth (refused while parsing, before the document is built).
nlohmann::json parse_json_text(const std::string& text, const std::string& file);

void require_object(const nlohmann::json& value, const std::string& path);

/// \brief Throws for the first key of `object` not in `allowed`, naming the nearest allowed key.
void reject_unknown_keys(const nlohmann::json& object, const std::string& path,
                         const std::vector<std::string>& allowed);

/// \brief The member `key`, or throws "missing required key".
const nlohmann::json& require_member(const nlohmann::json& object, const std::string& path,
                                     const std::string& key);

bool read_boolean(const nlohmann::json& value, const std::string& path);
std::string read_string(const nlohmann::json& value, const std::string& path);

/// \brief A string that must be one of `choices`; returns its index. The error names the nearest
/// choice and lists them all.
std::size_t read_choice(const nlohmann::json& value, const std::string& path,
                        const std::vector<std::string>& choices);

/// \brief object[key], or `fallback` when the key is absent (a reference into either).
inline const nlohmann::json& member_or(const nlohmann::json& object, const std::string& key,
                                       const nlohmann::json& fallback) {
  const auto it = object.find(key);
  return it == object.end() ? fallback : *it;
}

/// \brief Shared fallbacks for `member_or`: an absent object reads as `{}`, an absent value as
/// null.
inline const nlohmann::json& empty_json_object() {
  static const nlohmann::json value = nlohmann::json::object();
  return value;
}
inline const nlohmann::json& null_json() {
  static const nlohmann::json value;
  return value;
}

}  // namespace ctrlbench
