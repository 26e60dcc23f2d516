// Checked reading of declared values: a number, a whole number, a list or a vector within a
// Range, and a name of a NameTable. The errors state the allowed range or names, so that a
// parameter declaration is also its own error message. The JSON toolkit below knows no Range.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/json/json_reader.hpp"
#include "core/params/name_table.hpp"
#include "core/params/range.hpp"
#include "core/types.hpp"

namespace ctrlbench {

double read_number(const nlohmann::json& value, const std::string& path, const Range& range,
                   std::string_view name);
long long read_integer(const nlohmann::json& value, const std::string& path, const Range& range,
                       std::string_view name);

/// \brief A string that must name a value of `table`; returns that value.
template <class Enum, std::size_t N>
Enum read_enum(const nlohmann::json& value, const std::string& path,
               const NameTable<Enum, N>& table) {
  return table[read_choice(value, path, names_of(table))].value;
}

/// \brief A number array; every element must lie in `range`. A single number is accepted and
/// repeated `expected_size` times (once when `expected_size` = 0). `expected_size` = 0 accepts
/// any non-empty length.
std::vector<double> read_number_list(const nlohmann::json& value, const std::string& path,
                                     const Range& range, std::string_view name,
                                     std::size_t expected_size);

/// \brief read_number_list as an Eigen vector of length `expected_size`.
Vector read_vector(const nlohmann::json& value, const std::string& path, const Range& range,
                   std::string_view name, std::size_t expected_size);

}  // namespace ctrlbench
