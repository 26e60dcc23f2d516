// Lines of the values of a JSON text, by JSON path, so that an error found after parsing (an
// unknown key, a value out of range) names its line as a syntax error does. nlohmann's DOM keeps
// no positions (3.11), so the text is scanned once more, and only when an error is reported.
#pragma once

#include <string>
#include <string_view>
#include <unordered_map>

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
  std::unordered_map<std::string, int> lines_;
};

}  // namespace ctrlbench
