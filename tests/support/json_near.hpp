// Two JSON documents equal up to rounding: the same structure, keys and strings, and numbers
// within a relative tolerance. A committed result made on another machine differs from one made
// here in the last bits, where glibc picks its libm variants (FMA or not) by the processor: the
// same inputs, the same steps, other roundings.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace ctrlbench::test {

/// The JSON paths where `a` and `b` differ by more than `relative` (|a - b| <= relative *
/// max(|a|, |b|) for numbers; exactly otherwise), at most `limit` of them.
std::vector<std::string> json_differences(const nlohmann::json& a, const nlohmann::json& b,
                                          double relative, std::size_t limit = 20);

}  // namespace ctrlbench::test
