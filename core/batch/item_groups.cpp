#include "core/batch/item_groups.hpp"

#include <algorithm>

namespace ctrlbench {

std::vector<std::vector<std::size_t>> group_consecutive(const std::vector<std::string>& keys,
                                                        std::size_t max_size, std::size_t workers) {
  max_size = std::max<std::size_t>(1, max_size);
  workers = std::max<std::size_t>(1, workers);
  std::vector<std::vector<std::size_t>> groups;
  for (std::size_t first = 0; first < keys.size();) {
    std::size_t end = first + 1;
    if (!keys[first].empty()) {
      while (end < keys.size() && keys[end] == keys[first]) ++end;
    }
    const std::size_t stretch = end - first;
    std::size_t count = (stretch + max_size - 1) / max_size;
    count = std::min(stretch, (count + workers - 1) / workers * workers);
    for (std::size_t g = 0, position = first; g < count; ++g) {
      const std::size_t size = stretch / count + (g < stretch % count ? 1 : 0);
      groups.emplace_back();
      for (std::size_t k = 0; k < size; ++k) groups.back().push_back(position++);
    }
    first = end;
  }
  return groups;
}

}  // namespace ctrlbench
