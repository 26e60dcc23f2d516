// One slice of a batch, as --shard K/N names it: every N-th item from the K-th, so that each
// shard gets a mix of long and short items. Runs and tunings are split the same way, and the
// shards' files are named the same way (results-K-of-N.jsonl, tuned-K-of-N.json), so that a
// merge finds them.
#pragma once

#include <cstddef>
#include <optional>
#include <string>

namespace ctrlbench {

struct BatchShard {
  std::size_t index = 1;  ///< K, from 1
  std::size_t count = 1;  ///< N

  /// Whether the item at `position` (from 0) of the whole batch is this shard's.
  bool takes(std::size_t position) const { return position % count == index - 1; }
};

/// \brief "K/N" with 1 <= K <= N; throws InputError at "--shard" otherwise.
BatchShard parse_batch_shard(const std::string& text);

/// "STEM-K-of-N.EXT" for a shard, "STEM.EXT" for the whole batch (`extension` with its dot).
std::string shard_file_name(const std::string& stem, const std::string& extension,
                            const std::optional<BatchShard>& shard);

}  // namespace ctrlbench
