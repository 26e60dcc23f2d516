// Human-readable JSON paths ("runs[2].controller.params.kappa") for error messages.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace ctrlbench {

/// \brief Path of an object member: "parent.key", or "key" at the root.
std::string member_path(std::string_view parent, std::string_view key);

/// \brief Path of an array element: "parent[index]".
std::string element_path(std::string_view parent, std::size_t index);

}  // namespace ctrlbench
