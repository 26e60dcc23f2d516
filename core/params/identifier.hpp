// Names a suite gives its runs, sweeps, labels and itself. They become file and folder names
// (runs/<id>.csv, results/<suite name>/), so each is checked once, here, against one rule: short,
// of the characters [A-Za-z0-9._-], and unable to name a parent or hidden folder. The check is a
// loop over the characters, not a backtracking regular expression, so a name of any length is
// refused in time linear in its length and in constant stack.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace ctrlbench {

/// The longest name a suite may give: a run or sweep id, a grid label, the suite name.
inline constexpr std::size_t kMaxNameLength = 128;
/// The longest id of a run a sweep composes ("<sweep id>.<label>...s<sample>"): its CSV's
/// temporary name ".<id>.csv.tmp.<pid>" stays within the 255 bytes of a Linux file name.
inline constexpr std::size_t kMaxRunIdLength = 200;
/// The characters a name may hold, as a JSON Schema pattern (docs/suite.schema.json).
inline constexpr std::string_view kNamePattern = "^[A-Za-z0-9][A-Za-z0-9._-]*$";
inline constexpr std::string_view kLabelPattern = "^[A-Za-z0-9._-]+$";

enum class NameKind {
  kName,   ///< a run id, sweep id or suite name: starts with a letter or a digit
  kLabel,  ///< a grid label, a part of a run id: may start with '-' or '.' ("-0.5")
};

/// What is wrong with `name` as a name of this kind, or an empty string when nothing is.
std::string name_problem(std::string_view name, NameKind kind = NameKind::kName);

/// Throws InputError at `json_path` when `name` is not a valid name; `what` says what it names
/// ("run id", "sweep id", "label", "suite name").
void require_name(std::string_view name, const std::string& json_path, std::string_view what,
                  NameKind kind = NameKind::kName);

/// `text` with every character a name may not hold replaced by '_' (labels made from values).
std::string name_safe(std::string_view text);

}  // namespace ctrlbench
