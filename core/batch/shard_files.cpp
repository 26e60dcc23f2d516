#include "core/batch/shard_files.hpp"

#include <regex>
#include <vector>

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/files/file_digest.hpp"

namespace ctrlbench {

namespace {

/// `text` with every character a regular expression gives a meaning escaped.
std::string regex_literal(const std::string& text) {
  std::string out;
  for (const char c : text) {
    if (std::string_view(R"(\^$.|?*+()[]{})").find(c) != std::string_view::npos) out += '\\';
    out += c;
  }
  return out;
}

}  // namespace

ShardFiles find_shard_files(const std::filesystem::path& dir, const std::string& stem,
                            const std::string& extension, const std::string& command) {
  // At most nine digits each: a longer number in a file's name would overflow stoul, and no
  // batch has a billion shards.
  const std::regex shard_name(regex_literal(stem) + "-([0-9]{1,9})-of-([0-9]{1,9})" +
                              regex_literal(extension));
  ShardFiles found;
  for (const auto& item : std::filesystem::directory_iterator(dir)) {
    std::smatch match;
    const std::string name = item.path().filename().string();
    if (!std::regex_match(name, match, shard_name)) continue;
    const std::size_t n = std::stoul(match[2]);
    if (found.count != 0 && n != found.count) {
      throw InputError((dir / name).string(), "",
                       fmt::format("a shard of {}, beside shards of {}; allowed: the shards of one "
                                   "--shard K/N split (remove the others)",
                                   n, found.count));
    }
    found.count = n;
    found.files.emplace(std::stoul(match[1]), item.path());
  }
  if (found.files.empty()) {
    throw InputError(dir.string(), "",
                     fmt::format("no {}-K-of-N{} in the folder; allowed: the --out folder of `{}`",
                                 stem, extension, command));
  }
  std::vector<std::string> missing;
  for (std::size_t k = 1; k <= found.count; ++k) {
    if (found.files.count(k) == 0) missing.push_back(fmt::format("{}/{}", k, found.count));
  }
  if (!missing.empty()) {
    throw InputError(dir.string(), "",
                     fmt::format("shards {} have not finished (no {}-K-of-N{}); allowed: run "
                                 "them, then --merge",
                                 fmt::join(missing, ", "), stem, extension));
  }
  return found;
}

std::string shard_document_checksum(nlohmann::json shard) {
  shard.erase("sha256");
  return sha256_hex(shard.dump());
}

void require_shard_document_checksum(const nlohmann::json& shard, const std::filesystem::path& file,
                                     const std::string& command) {
  const auto checksum = shard.find("sha256");
  if (checksum == shard.end() || !checksum->is_string() ||
      checksum->get_ref<const std::string&>() != shard_document_checksum(shard)) {
    throw InputError(file.string(), "sha256",
                     fmt::format("the shard does not match its checksum: it was changed after "
                                 "ctrlbench wrote it; allowed: the shard as `{}` wrote it (run "
                                 "that shard again)",
                                 command));
  }
}

}  // namespace ctrlbench
