// Lines of the values of a JSON text, by JSON path, so that an error found after parsing (an
// unknown key, a value out of range) names its line as a syntax error does. nlohmann's DOM keeps
// no positions (3.11), so the text is scanned once more, and only when an error is reported.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace ctrlbench {

class JsonLineMap {
 public:
  /// Scans `text`, a JSON document. Text after a syntax error is ignored: the values before it
  /// keep their lines.
  explicit JsonLineMap(std::string_view text);

  /// The line (from 1) of the value at `path` (the format of member_path and element_path); for
  /// an object member, the line of its key. A path the text does not hold (a default, a value
  /// made by a sweep) gets the line of its nearest enclosing value. 0 when only the document
  /// itself encloses it: its line would tell nothing.
  int line_of(std::string_view path) const;

 private:
  /// One value of the document. Its path is its parent's path followed by `step` (".key",
  /// "[index]", or "key" at the top), so the map holds each key once: time and memory are linear
  /// in the text, whatever the depth (a path per value would make them quadratic).
  struct Node {
    int parent = -1;
    std::string step;
    int line = 0;
  };

  /// The node of the value at `parent` + `step`; made, with `line`, when new.
  int child(int parent, std::string step, int line);
  /// The full path of a node, rebuilt from its steps.
  std::string path_of(int node) const;

  std::vector<Node> nodes_;
  /// Hash of each node's full path -> the nodes with that hash (the path is compared on lookup).
  std::unordered_multimap<std::uint64_t, int> by_hash_;
  std::vector<std::uint64_t> hashes_;
};

}  // namespace ctrlbench
