// Items that one worker computes together: runs integrated in lockstep (core/sim/lockstep_loop.hpp)
// are a batch's items grouped by a key. A group's results are each item's own, so grouping
// changes the speed of a batch, never its bytes.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace ctrlbench {

/// \brief Positions [0, keys.size()) in groups: consecutive positions with equal non-empty keys
/// share groups of at most `max_size`; a position with an empty key is a group of its own. A
/// stretch of equal keys is cut into groups of sizes that differ by at most one, as few as
/// `max_size` allows but a multiple of `workers` where the stretch has that many positions,
/// so that every worker gets as much to do. The groups hold every position once, in order.
std::vector<std::vector<std::size_t>> group_consecutive(const std::vector<std::string>& keys,
                                                        std::size_t max_size,
                                                        std::size_t workers = 1);

}  // namespace ctrlbench
