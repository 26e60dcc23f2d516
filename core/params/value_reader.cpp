#include "core/params/value_reader.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/json/json_path.hpp"
#include "core/support/printable_text.hpp"

namespace ctrlbench {

double read_number(const nlohmann::json& value, const std::string& path, const Range& range,
                   std::string_view name) {
  if (!value.is_number()) {
    throw InputError(
        "", path,
        fmt::format(
            "expected a number ({}), got {}", range.describe(name),
            json_type_name(value) +
                (value.is_string() ? " \"" + printable_excerpt(value.get<std::string>()) + "\""
                                   : std::string())));
  }
  const double x = value.get<double>();
  if (!range.contains(x)) {
    throw InputError("", path,
                     fmt::format("{} = {} is out of range; allowed: {}", name,
                                 value.is_number_float() ? format_number(x) : value.dump(),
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
  // Beyond +-2^63 the conversion to long long is undefined (it wrapped to 0 or to -2^63).
  if (value.is_number_unsigned()) {
    const auto exact = value.get<std::uint64_t>();
    if (exact >= static_cast<std::uint64_t>(1) << 63) {
      throw InputError(
          "", path,
          fmt::format("{} = {} is too large; allowed: a whole number below 2^63", name, exact));
    }
    return static_cast<long long>(exact);
  }
  if (value.is_number_integer()) return value.get<long long>();
  constexpr double kTwoTo63 = 9223372036854775808.0;
  if (!(x >= -kTwoTo63 && x < kTwoTo63)) {
    throw InputError("", path,
                     fmt::format("{} = {} is too large; allowed: a whole number of magnitude "
                                 "below 2^63 ({})",
                                 name, format_number(x), range.describe(name)));
  }
  return static_cast<long long>(x);
}

std::vector<double> read_number_list(const nlohmann::json& value, const std::string& path,
                                     const Range& range, std::string_view name,
                                     std::size_t expected_size) {
  if (value.is_number()) {  // one number for every entry
    return std::vector<double>(std::max<std::size_t>(expected_size, 1),
                               read_number(value, path, range, name));
  }
  if (!value.is_array()) {
    throw InputError("", path,
                     fmt::format("expected an array of numbers, or one number for all of "
                                 "them, got {}",
                                 json_type_name(value)));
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
