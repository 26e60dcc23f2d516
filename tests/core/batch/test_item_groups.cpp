// Grouping a batch's items for its workers (core/batch/item_groups.hpp).
#include <catch2/catch.hpp>

#include "core/batch/item_groups.hpp"

using namespace ctrlbench;

namespace {
using Groups = std::vector<std::vector<std::size_t>>;
}  // namespace

TEST_CASE("item groups: equal consecutive keys share groups of at most the size asked, in order",
          "[batch]") {
  const std::vector<std::string> keys = {"a", "a", "a", "", "a", "b", "b", "a", "a", "a", "a", "a"};
  // One worker: as few groups as the size allows, their sizes within one of each other.
  CHECK(group_consecutive(keys, 4) == Groups{{0, 1, 2}, {3}, {4}, {5, 6}, {7, 8, 9}, {10, 11}});
  CHECK(group_consecutive({}, 4).empty());
  // Empty keys never share, even with each other.
  CHECK(group_consecutive({"", ""}, 4) == Groups{{0}, {1}});
  CHECK(group_consecutive({"x", "x", "x"}, 1) == Groups{{0}, {1}, {2}});
}

TEST_CASE("item groups: a stretch is cut into a multiple of the workers", "[batch]") {
  // Ten cases on two workers: five each, not eight and two.
  const std::vector<std::string> ten(10, "k");
  CHECK(group_consecutive(ten, 8, 2) == Groups{{0, 1, 2, 3, 4}, {5, 6, 7, 8, 9}});
  CHECK(group_consecutive(ten, 4, 2) == Groups{{0, 1, 2}, {3, 4, 5}, {6, 7}, {8, 9}});
  // Fewer positions than workers: one each.
  CHECK(group_consecutive({"k", "k", "k"}, 8, 4) == Groups{{0}, {1}, {2}});
  // 64 runs on one and on two workers: groups of eight.
  const std::vector<std::string> sweep(64, "k");
  for (std::size_t workers : {1, 2}) {
    const Groups groups = group_consecutive(sweep, 8, workers);
    REQUIRE(groups.size() == 8);
    std::size_t next = 0;
    for (const auto& group : groups) {
      CHECK(group.size() == 8);
      for (std::size_t position : group) CHECK(position == next++);
    }
  }
}
