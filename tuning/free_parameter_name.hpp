// The name of a free parameter as a tuning section and tuned.json write it: "kp", a number
// parameter or a joint vector named whole, or "kp[1]", one joint of a joint vector. Both the
// suite's section and a tuned file are read through this one check, so that a name from a
// stranger's file is refused with its path rather than parsed blindly.
#pragma once

#include <cstddef>
#include <optional>
#include <string>

namespace ctrlbench {

struct FreeParameterName {
  std::string parameter;             ///< "kp"
  std::optional<std::size_t> entry;  ///< the joint of "kp[1]"
};

/// The most digits a joint index may have: far more joints than any arm.
inline constexpr std::size_t kMaxJointIndexDigits = 4;

/// \brief "kp" or "kp[J]" with J a whole number of at most kMaxJointIndexDigits digits.
/// Throws InputError at `path` for anything else ("kd[abc]", "kd[", "kd[]", "kd[99999]").
FreeParameterName parse_free_parameter_name(const std::string& name, const std::string& path);

}  // namespace ctrlbench
