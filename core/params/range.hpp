// Allowed interval of a numeric parameter, and its wording in error messages ("0 < gamma < 1").
#pragma once

#include <limits>
#include <string>
#include <string_view>

#include <nlohmann/json_fwd.hpp>

namespace ctrlbench {

struct Range {
  double lower = -std::numeric_limits<double>::infinity();
  double upper = std::numeric_limits<double>::infinity();
  bool lower_open = true;  ///< true: lower itself is excluded
  bool upper_open = true;

  static Range any() { return {}; }
  static Range greater_than(double v) {
    return {v, std::numeric_limits<double>::infinity(), true, true};
  }
  static Range at_least(double v) {
    return {v, std::numeric_limits<double>::infinity(), false, true};
  }
  static Range open(double lo, double hi) { return {lo, hi, true, true}; }
  static Range closed(double lo, double hi) { return {lo, hi, false, false}; }

  bool contains(double x) const;
  bool bounded_below() const { return lower > -std::numeric_limits<double>::infinity(); }
  bool bounded_above() const { return upper < std::numeric_limits<double>::infinity(); }

  /// \brief The interval in words, with `name` as the variable: "0 < gamma < 1", "k3 >= 0.5",
  /// "any finite number".
  std::string describe(std::string_view name) const;

  /// \brief {"min": .., "min_exclusive": .., "max": .., "max_exclusive": ..}, only the finite ends.
  nlohmann::json to_json() const;
};

/// \brief Shortest decimal text that reads back to the same double ("0.001", "1e-05").
std::string format_number(double x);

}  // namespace ctrlbench
