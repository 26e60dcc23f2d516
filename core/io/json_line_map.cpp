#include "core/io/json_line_map.hpp"

#include <vector>

#include "core/io/json_path.hpp"

namespace ctrlbench {
namespace {

/// A hand-made iterative scanner, not a recursive one: a fuzzed document nests deeply.
class Scanner {
 public:
  explicit Scanner(std::string_view text) : text_(text) {}

  bool at_end() const { return pos_ >= text_.size(); }
  char peek() const { return at_end() ? '\0' : text_[pos_]; }
  int line() const { return line_; }
  void advance() { ++pos_; }

  void skip_whitespace() {
    while (!at_end()) {
      const char c = text_[pos_];
      if (c != ' ' && c != '\t' && c != '\n' && c != '\r') return;
      if (c == '\n') ++line_;
      ++pos_;
    }
  }

  /// A string at the cursor, its escapes of one character decoded. A \uXXXX escape is kept as
  /// written: such a key then finds no match, and its errors get the enclosing value's line.
  std::string read_string() {
    std::string out;
    advance();  // the opening quote
    while (!at_end() && text_[pos_] != '"') {
      char c = text_[pos_++];
      if (c == '\\' && !at_end()) {
        const char escaped = text_[pos_++];
        switch (escaped) {
          case 'n':
            c = '\n';
            break;
          case 't':
            c = '\t';
            break;
          case 'r':
            c = '\r';
            break;
          case 'b':
            c = '\b';
            break;
          case 'f':
            c = '\f';
            break;
          case 'u':
            out += "\\u";
            continue;
          default:  // '"', '\\', '/'
            c = escaped;
        }
      }
      out += c;
    }
    advance();  // the closing quote
    return out;
  }

  /// A number, true, false or null.
  void skip_literal() {
    while (!at_end()) {
      const char c = text_[pos_];
      if (c == ',' || c == ']' || c == '}' || c == ' ' || c == '\t' || c == '\n' || c == '\r') {
        return;
      }
      ++pos_;
    }
  }

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
  int line_ = 1;
};

struct OpenValue {
  std::string path;
  bool is_array = false;
  std::size_t next_index = 0;
};

}  // namespace

JsonLineMap::JsonLineMap(std::string_view text) {
  Scanner scanner(text);
  std::vector<OpenValue> open;
  std::string path;  // of the value the scanner reads next

  // Reads a member's key and colon; false when the text is malformed there.
  const auto read_key = [&]() {
    scanner.skip_whitespace();
    if (scanner.peek() != '"') return false;
    const int key_line = scanner.line();
    path = member_path(open.back().path, scanner.read_string());
    lines_[path] = key_line;  // the last of duplicate keys wins, as in nlohmann's DOM
    scanner.skip_whitespace();
    if (scanner.peek() != ':') return false;
    scanner.advance();
    return true;
  };

  while (true) {
    // A value starts here.
    scanner.skip_whitespace();
    if (scanner.at_end()) return;
    lines_.try_emplace(path, scanner.line());
    const char c = scanner.peek();
    bool value_ended = true;
    if (c == '{' || c == '[') {
      scanner.advance();
      open.push_back({path, c == '[', 0});
      scanner.skip_whitespace();
      const char close = c == '[' ? ']' : '}';
      if (scanner.peek() == close) {
        scanner.advance();
        open.pop_back();
      } else if (c == '[') {
        path = element_path(open.back().path, 0);
        value_ended = false;
      } else {
        if (!read_key()) return;
        value_ended = false;
      }
    } else if (c == '"') {
      scanner.read_string();
    } else {
      scanner.skip_literal();
    }
    // After a value: close what ends here, then go to the next member or element.
    while (value_ended) {
      scanner.skip_whitespace();
      if (open.empty() || scanner.at_end()) return;
      const char next = scanner.peek();
      scanner.advance();
      if (next == ',') {
        OpenValue& parent = open.back();
        if (parent.is_array) {
          path = element_path(parent.path, ++parent.next_index);
        } else if (!read_key()) {
          return;
        }
        value_ended = false;
      } else if (next == ']' || next == '}') {
        open.pop_back();
      } else {
        return;  // malformed
      }
    }
  }
}

int JsonLineMap::line_of(std::string_view path) const {
  while (!path.empty()) {
    if (const auto it = lines_.find(std::string(path)); it != lines_.end()) return it->second;
    // The enclosing value: drop the last "[index]" or ".key".
    const std::size_t cut = path.back() == ']' ? path.rfind('[') : path.find_last_of(".[");
    if (cut == std::string_view::npos) return 0;
    path = path.substr(0, cut);
  }
  return 0;
}

}  // namespace ctrlbench
