// The names of an enum's values, declared once per enum: the parser, the writer and the docs
// all read the same table, so a value's spelling cannot differ between reading and writing.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace ctrlbench {

template <class Enum>
struct NamedValue {
  Enum value;
  std::string_view name;
};

/// \brief The table of an enum's names, in the order users see them (the first is listed first
/// in messages and docs).
template <class Enum, std::size_t N>
using NameTable = std::array<NamedValue<Enum>, N>;

/// \brief The name of `value`. A value missing from its table is a programming error.
template <class Enum, std::size_t N>
std::string name_of(const NameTable<Enum, N>& table, Enum value) {
  for (const auto& entry : table) {
    if (entry.value == value) return std::string(entry.name);
  }
  throw std::logic_error("enum value without a name");
}

/// \brief The value named `name`, or nothing.
template <class Enum, std::size_t N>
std::optional<Enum> value_named(const NameTable<Enum, N>& table, std::string_view name) {
  for (const auto& entry : table) {
    if (entry.name == name) return entry.value;
  }
  return std::nullopt;
}

/// \brief Every name, in table order (for messages, choices and docs).
template <class Enum, std::size_t N>
std::vector<std::string> names_of(const NameTable<Enum, N>& table) {
  std::vector<std::string> out;
  out.reserve(N);
  for (const auto& entry : table) out.emplace_back(entry.name);
  return out;
}

}  // namespace ctrlbench
