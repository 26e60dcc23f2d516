// Benchmark fixtures built on first use and kept for the process: a benchmark's first call (a
// timing pass) builds it, so the allocation-counting pass that follows sees the timed body alone.
#pragma once

#include <map>
#include <memory>
#include <string>

namespace ctrlbench::bench {

/// The fixture for `key`, made by `make()` (returning std::unique_ptr<Fixture>) the first time.
template <typename Fixture, typename Make>
Fixture& cached(const std::string& key, Make&& make) {
  static std::map<std::string, std::unique_ptr<Fixture>> fixtures;
  auto& slot = fixtures[key];
  if (!slot) slot = make();
  return *slot;
}

}  // namespace ctrlbench::bench
