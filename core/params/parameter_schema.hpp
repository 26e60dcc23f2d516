// Declarative parameter descriptions. A component (controller, plant, reference, disturbance)
// declares its parameters once; the same description validates user JSON, fills defaults, and is
// printed by `ctrlbench describe`.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/params/range.hpp"

namespace ctrlbench {

enum class ParameterType { kNumber, kInteger, kBoolean, kString, kNumberList, kObjectList };

class ParameterSchema;

struct ParameterSpec {
  std::string name;
  ParameterType type = ParameterType::kNumber;
  nlohmann::json default_value;      ///< null: the parameter is required
  Range range;                       ///< for numbers, integers and every list element
  std::vector<std::string> choices;  ///< for strings: the allowed values (empty: any)
  std::size_t list_size = 0;         ///< for lists: required length (0: any non-empty)
  bool list_size_is_dof = false;     ///< for lists: length must equal the arm's DOF
  std::size_t max_list_size = 0;     ///< for lists: at most this many entries (0: no cap)
  /// Absent (or null) means "none": resolves to null instead of a default.
  bool optional = false;
  std::string unit;
  std::string description;
  std::shared_ptr<const ParameterSchema> element_schema;  ///< for object lists: each element's keys
};

class ParameterSchema {
 public:
  ParameterSchema& number(std::string name, double default_value, Range range, std::string unit,
                          std::string description);
  ParameterSchema& integer(std::string name, long long default_value, Range range,
                           std::string description);
  ParameterSchema& boolean(std::string name, bool default_value, std::string description);
  /// A free string (a file name, say); a null default means the parameter is required.
  ParameterSchema& text(std::string name, nlohmann::json default_value, std::string description);
  ParameterSchema& choice(std::string name, std::string default_value,
                          std::vector<std::string> choices, std::string description);
  /// A number list of fixed length (list_size > 0) or any length (0).
  ParameterSchema& number_list(std::string name, const std::vector<double>& default_value,
                               Range range, std::size_t list_size, std::string unit,
                               std::string description);
  /// A per-joint number list; a single number is repeated for every joint. A null default means
  /// the parameter is required.
  ParameterSchema& joint_vector(std::string name, nlohmann::json default_value, Range range,
                                std::string unit, std::string description);

  /// A per-joint number list that may be absent: absent or null resolves to null ("none").
  ParameterSchema& optional_joint_vector(std::string name, Range range, std::string unit,
                                         std::string description);
  /// A number that may be absent: absent or null resolves to null.
  ParameterSchema& optional_number(std::string name, Range range, std::string unit,
                                   std::string description);
  /// A whole number that may be absent: absent or null resolves to null.
  ParameterSchema& optional_integer(std::string name, Range range, std::string description);
  /// A number without a default: the object must give it.
  ParameterSchema& required_number(std::string name, Range range, std::string unit,
                                   std::string description);
  /// Caps the length of the list declared last (its values are one table column each, say).
  ParameterSchema& at_most(std::size_t max_items);

  /// A list of objects, each validated against `element` (e.g. the terms of a sum of sinusoids).
  ParameterSchema& object_list(std::string name, nlohmann::json default_value,
                               ParameterSchema element, std::string description);

  /// Every parameter of `other`, in its order, after those declared so far (a group of
  /// parameters several components share).
  ParameterSchema& include(const ParameterSchema& other);

  const std::vector<ParameterSpec>& parameters() const { return specs_; }
  std::vector<std::string> names() const;

  /// \brief Validates `given` (an object, or null for "all defaults") and returns a complete
  /// object: every parameter present, defaults filled in, joint vectors expanded to `dof`
  /// entries. Throws InputError naming `path` + key and the allowed range.
  nlohmann::json resolve(const nlohmann::json& given, const std::string& path,
                         std::size_t dof) const;

  /// \brief Machine-readable description (name, type, default, range, unit, meaning).
  nlohmann::json describe() const;

 private:
  ParameterSpec& add(ParameterSpec spec);
  std::vector<ParameterSpec> specs_;
};

std::string parameter_type_name(ParameterType type);

}  // namespace ctrlbench
