// The finished shards of one batch in its folder, as a merge reads them: every STEM-K-of-N.EXT of
// one --shard K/N split, all N of them, and each shard document's checksum, so that a shard edited
// after it was written is refused rather than merged. `ctrlbench tune --merge` and
// `ctrlbench falsify --merge` join their shards through it.
#pragma once

#include <cstddef>
#include <filesystem>
#include <map>
#include <string>

#include <nlohmann/json.hpp>

namespace ctrlbench {

/// The shard files found, by K (from 1), of a split into `count`.
struct ShardFiles {
  std::size_t count = 0;
  std::map<std::size_t, std::filesystem::path> files;
};

/// \brief Every `STEM-K-of-N.EXT` in `dir` (`extension` with its dot). Throws InputError for a
/// folder without one, shards of two splits, or a split with shards missing; `command` is the
/// command that writes them ("ctrlbench tune SUITE --shard K/N"), as the messages name it.
ShardFiles find_shard_files(const std::filesystem::path& dir, const std::string& stem,
                            const std::string& extension, const std::string& command);

/// The SHA-256 of a shard document without its "sha256" member, as compact JSON.
std::string shard_document_checksum(nlohmann::json shard);

/// \brief Throws InputError at "sha256" unless `shard` (read from `file`) holds its checksum:
/// it was changed after `command` wrote it.
void require_shard_document_checksum(const nlohmann::json& shard, const std::filesystem::path& file,
                                     const std::string& command);

}  // namespace ctrlbench
