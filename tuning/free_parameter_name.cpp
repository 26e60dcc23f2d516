#include "tuning/free_parameter_name.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/support/printable_text.hpp"

namespace ctrlbench {

FreeParameterName parse_free_parameter_name(const std::string& name, const std::string& path) {
  const auto open = name.find('[');
  const auto refuse = [&]() {
    throw InputError("", path,
                     fmt::format("'{}' is not a parameter name; allowed: NAME, or NAME[JOINT] "
                                 "for one joint of a joint vector (NAME[0] is the first, at most "
                                 "{} digits)",
                                 printable_excerpt(name), kMaxJointIndexDigits));
  };
  if (name.empty() || open == 0) refuse();
  if (open == std::string::npos) {
    if (name.find(']') != std::string::npos) refuse();
    return {name, std::nullopt};
  }
  const std::size_t digits = name.size() - open - 2;  // between '[' and the closing ']'
  const bool well_formed = name.size() >= open + 3 && name.back() == ']' &&
                           digits <= kMaxJointIndexDigits &&
                           std::all_of(name.begin() + static_cast<std::ptrdiff_t>(open) + 1,
                                       name.end() - 1, [](char c) { return c >= '0' && c <= '9'; });
  if (!well_formed) refuse();
  std::size_t entry = 0;
  for (std::size_t i = open + 1; i + 1 < name.size(); ++i) {
    entry = entry * 10 + static_cast<std::size_t>(name[i] - '0');
  }
  return {name.substr(0, open), entry};
}

}  // namespace ctrlbench
