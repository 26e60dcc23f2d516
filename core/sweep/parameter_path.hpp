// Parameter paths of sweep axes: "controller.params.kappa", "initial_state.q[1]", "plant.true.m1".
// A path names one value inside a run's JSON: members by name, array elements by [index].
#pragma once

#include <cstddef>
#include <string>
#include <variant>
#include <vector>

#include <nlohmann/json.hpp>

namespace ctrlbench {

class ParameterPath {
 public:
  using Step = std::variant<std::string, std::size_t>;  ///< a member name or an array index

  /// An index has at most this many digits: no array of a suite comes near 10^9 entries.
  static constexpr std::size_t kMaxIndexDigits = 9;

  /// \brief Parses `text`; throws InputError at `json_path` when it is not a path.
  static ParameterPath parse(const std::string& text, const std::string& json_path);

  const std::string& text() const { return text_; }
  const std::vector<Step>& steps() const { return steps_; }

  /// The value at the path, or nullptr when any step is missing.
  const nlohmann::json* find(const nlohmann::json& document) const;

  /// \brief Sets the value at the path, creating missing objects on the way. An array step needs
  /// the array: when `document` lacks it, it is copied from `fallback` (the resolved run) first.
  /// Throws InputError at `json_path` when the path cannot be set.
  void assign(nlohmann::json& document, nlohmann::json value, const nlohmann::json& fallback,
              const std::string& json_path) const;

 private:
  std::string text_;
  std::vector<Step> steps_;
};

}  // namespace ctrlbench
