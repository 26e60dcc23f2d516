// Which runs of a suite a command runs: all, or those --only names by id and --sweep by sweep
// (in suite order), and of those the slice of --shard K/N (every N-th run from the K-th, so each
// shard gets a mix of long and short runs).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/batch/batch_shard.hpp"
#include "core/suite/suite.hpp"

namespace ctrlbench {

/// The runs chosen by name: every run when both lists are empty, else the runs `only` names
/// and the runs of each sweep `sweeps` names.
struct RunChoice {
  std::vector<std::string> only;    ///< run ids
  std::vector<std::string> sweeps;  ///< sweep ids: all the runs of each
  /// How the caller names them in messages: the command line's "--only" and "--sweep", the
  /// Python module's "only" and "sweep".
  std::string only_option = "--only";
  std::string sweep_option = "--sweep";
};

struct RunSelection {
  std::vector<std::size_t> indices;  ///< suite positions, increasing
  /// {"only": ids or null, "shard": [K, N] or null, "total"}, and "sweeps" when chosen by sweep
  nlohmann::json description;
};

/// \brief Throws InputError for an id the suite does not have, run or sweep (with a
/// suggestion), naming the caller's option.
RunSelection select_runs(const Suite& suite, const RunChoice& choice, const std::string& shard);

}  // namespace ctrlbench
