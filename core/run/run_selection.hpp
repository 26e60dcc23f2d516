// Which runs of a suite a command runs: all, the ids of --only (in suite order), and of those
// the slice of --shard K/N (every N-th run from the K-th, so each shard gets a mix of long and
// short runs).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/io/suite.hpp"

namespace ctrlbench {

struct Shard {
  std::size_t index = 1;  ///< K, from 1
  std::size_t count = 1;  ///< N
};

/// \brief "K/N" with 1 <= K <= N; throws InputError at "--shard" otherwise.
Shard parse_shard(const std::string& text);

struct RunSelection {
  std::vector<std::size_t> indices;  ///< suite positions, increasing
  nlohmann::json description;        ///< {"only": ids or null, "shard": [K, N] or null, "total"}
};

/// \brief Throws InputError for an id of `only` the suite does not have (with a suggestion),
/// naming `only_option` (the command line's "--only", the Python module's "only").
RunSelection select_runs(const Suite& suite, const std::vector<std::string>& only,
                         const std::string& shard, const std::string& only_option = "--only");

}  // namespace ctrlbench
