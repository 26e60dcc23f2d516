#include "core/params/range.hpp"

#include <cmath>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

namespace ctrlbench {

bool Range::contains(double x) const {
  if (!std::isfinite(x)) return false;
  const bool above_lower = lower_open ? x > lower : x >= lower;
  const bool below_upper = upper_open ? x < upper : x <= upper;
  return above_lower && below_upper;
}

std::string Range::describe(std::string_view name) const {
  const std::string lo = format_number(lower);
  const std::string hi = format_number(upper);
  if (bounded_below() && bounded_above()) {
    return fmt::format("{} {} {} {} {}", lo, lower_open ? "<" : "<=", name,
                       upper_open ? "<" : "<=", hi);
  }
  if (bounded_below()) return fmt::format("{} {} {}", name, lower_open ? ">" : ">=", lo);
  if (bounded_above()) return fmt::format("{} {} {}", name, upper_open ? "<" : "<=", hi);
  return "any finite number";
}

nlohmann::json Range::to_json() const {
  nlohmann::json j = nlohmann::json::object();
  if (bounded_below()) {
    j["min"] = lower;
    j["min_exclusive"] = lower_open;
  }
  if (bounded_above()) {
    j["max"] = upper;
    j["max_exclusive"] = upper_open;
  }
  return j;
}

std::string format_number(double x) { return fmt::format("{}", x); }

}  // namespace ctrlbench
