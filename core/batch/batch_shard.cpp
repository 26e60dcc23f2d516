#include "core/batch/batch_shard.hpp"

#include <charconv>

#include <fmt/format.h>

#include "core/error.hpp"

namespace ctrlbench {

BatchShard parse_batch_shard(const std::string& text) {
  const auto fail = [&] {
    return InputError(
        "", "--shard",
        fmt::format("'{}' is not a shard; write K/N with 1 <= K <= N, as in 2/8", text));
  };
  const auto slash = text.find('/');
  if (slash == std::string::npos) throw fail();
  BatchShard shard;
  const auto parse = [&](std::size_t from, std::size_t to, std::size_t& value) {
    const char* first = text.data() + from;
    const char* last = text.data() + to;
    const auto [end, error] = std::from_chars(first, last, value);
    if (error != std::errc() || end != last || first == last) throw fail();
  };
  parse(0, slash, shard.index);
  parse(slash + 1, text.size(), shard.count);
  if (shard.count < 1 || shard.index < 1 || shard.index > shard.count) throw fail();
  return shard;
}

std::string shard_file_name(const std::string& stem, const std::string& extension,
                            const std::optional<BatchShard>& shard) {
  return shard ? fmt::format("{}-{}-of-{}{}", stem, shard->index, shard->count, extension)
               : stem + extension;
}

}  // namespace ctrlbench
