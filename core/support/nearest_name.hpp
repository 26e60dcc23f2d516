// "Did you mean ...?" suggestions for unknown keys and names.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace ctrlbench {

/// \brief Levenshtein distance between two strings (case-sensitive).
std::size_t edit_distance(std::string_view a, std::string_view b);

/// \brief The candidate closest to `given`, if it is close enough to be a plausible typo
/// (at most a third of the longer name's length, and at least 1 edit, or a case-only difference).
std::optional<std::string> nearest_name(std::string_view given,
                                        const std::vector<std::string>& candidates);

/// \brief " (did you mean 'x'?)" or "" when nothing is close.
std::string did_you_mean(std::string_view given, const std::vector<std::string>& candidates);

/// \brief "a, b, c": the candidates joined for a message.
std::string join_names(const std::vector<std::string>& names);

}  // namespace ctrlbench
