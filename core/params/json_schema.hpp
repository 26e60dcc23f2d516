// JSON Schema (draft 2020-12) of the values a ParameterSchema accepts: the machine-readable twin
// of the checks ParameterSchema::resolve makes, for editors and other tools.
#pragma once

#include <map>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/params/parameter_schema.hpp"
#include "core/params/range.hpp"

namespace ctrlbench {

/// {"type": "number", "minimum" / "exclusiveMinimum", "maximum" / "exclusiveMaximum"}.
nlohmann::json number_schema(const Range& range, bool integer = false);

/// {"type": "string", "description"}.
nlohmann::json string_schema(const char* description);

/// A name (core/params/identifier.hpp): a string of `pattern`, 1 to kMaxNameLength characters.
nlohmann::json name_schema(std::string_view pattern, const std::string& description);

/// An object whose keys are the parameters, each with its type, range, default and meaning. An
/// optional parameter also takes null. With `nullable_members`, every key takes null: a run's
/// settings object is a merge patch over "defaults" (RFC 7396), where null removes a value.
nlohmann::json object_schema(const ParameterSchema& parameters, bool nullable_members = false);

/// \brief {"type": "object", "properties", "additionalProperties": false}: one property per key
/// of `keys` (a reader's key list), each from `schemas`, so that the schema names exactly the keys
/// the reader accepts; with `nullable`, each also takes null (a merge patch's removal). Throws
/// std::logic_error for a key without a schema.
nlohmann::json closed_object_schema(const std::vector<std::string>& keys,
                                    const std::map<std::string, nlohmann::json>& schemas,
                                    bool nullable = false);

}  // namespace ctrlbench
