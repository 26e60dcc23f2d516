// The keys a sweep object may hold. The sweep reader rejects any other key, and the suite's JSON
// schema (core/suite/suite_schema.hpp) is built from the same lists.
#pragma once

#include <string>
#include <vector>

namespace ctrlbench::sweep_keys {

inline const std::vector<std::string> kSweep = {
    "id", "description", "group", "run", "grid", "random", "group_by", "timeseries", "paired"};
inline const std::vector<std::string> kPaired = {"baseline", "metrics"};
inline const std::vector<std::string> kGridAxis = {"path", "values", "labels"};
inline const std::vector<std::string> kRandom = {"count", "seed", "axes"};
inline const std::vector<std::string> kRandomAxis = {"path", "distribution", "low",  "high",
                                                     "mean", "std",          "apply"};

}  // namespace ctrlbench::sweep_keys
