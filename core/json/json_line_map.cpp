#include "core/json/json_line_map.hpp"

#include <cstdint>
#include <vector>

#include <fmt/format.h>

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

  /// A string at the cursor, its escapes decoded as nlohmann decodes them (\uXXXX and surrogate
  /// pairs to UTF-8), so that a key written with escapes finds its path.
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
            append_utf8(out, read_code_point());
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

  /// The code point of a \uXXXX escape whose "\u" was read, joining a surrogate pair; U+FFFD
  /// for a malformed one (the parser refuses the text anyway).
  std::uint32_t read_code_point() {
    const std::uint32_t first = read_hex4();
    if (first < 0xD800 || first > 0xDBFF) return first;
    if (pos_ + 1 < text_.size() && text_[pos_] == '\\' && text_[pos_ + 1] == 'u') {
      pos_ += 2;
      const std::uint32_t second = read_hex4();
      if (second >= 0xDC00 && second <= 0xDFFF) {
        return 0x10000 + ((first - 0xD800) << 10) + (second - 0xDC00);
      }
    }
    return 0xFFFD;
  }

  std::uint32_t read_hex4() {
    std::uint32_t value = 0;
    for (int k = 0; k < 4; ++k) {
      if (at_end()) return 0xFFFD;
      const char c = text_[pos_++];
      value <<= 4;
      if (c >= '0' && c <= '9') {
        value |= static_cast<std::uint32_t>(c - '0');
      } else if (c >= 'a' && c <= 'f') {
        value |= static_cast<std::uint32_t>(c - 'a' + 10);
      } else if (c >= 'A' && c <= 'F') {
        value |= static_cast<std::uint32_t>(c - 'A' + 10);
      } else {
        return 0xFFFD;
      }
    }
    return value;
  }

  static void append_utf8(std::string& out, std::uint32_t code_point) {
    if (code_point < 0x80) {
      out += static_cast<char>(code_point);
    } else if (code_point < 0x800) {
      out += static_cast<char>(0xC0 | (code_point >> 6));
      out += static_cast<char>(0x80 | (code_point & 0x3F));
    } else if (code_point < 0x10000) {
      out += static_cast<char>(0xE0 | (code_point >> 12));
      out += static_cast<char>(0x80 | ((code_point >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (code_point & 0x3F));
    } else {
      out += static_cast<char>(0xF0 | (code_point >> 18));
      out += static_cast<char>(0x80 | ((code_point >> 12) & 0x3F));
      out += static_cast<char>(0x80 | ((code_point >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (code_point & 0x3F));
    }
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

/// FNV-1a over the bytes of a path, extended a step at a time: the hash of "a.b" is that of "a"
/// extended by ".b", so a node's hash costs the length of its own step only.
std::uint64_t extend_hash(std::uint64_t hash, std::string_view bytes) {
  for (const char c : bytes) {
    hash ^= static_cast<unsigned char>(c);
    hash *= 1099511628211ULL;
  }
  return hash;
}
constexpr std::uint64_t kEmptyPathHash = 14695981039346656037ULL;

struct OpenValue {
  int node = 0;
  bool is_array = false;
  std::size_t next_index = 0;
};

std::string index_step(std::size_t index) { return fmt::format("[{}]", index); }

}  // namespace

int JsonLineMap::child(int parent, std::string step, int line) {
  const std::uint64_t hash =
      extend_hash(parent < 0 ? kEmptyPathHash : hashes_[static_cast<std::size_t>(parent)], step);
  const auto [first, last] = by_hash_.equal_range(hash);
  for (auto it = first; it != last; ++it) {
    const Node& node = nodes_[static_cast<std::size_t>(it->second)];
    if (node.parent == parent && node.step == step) return it->second;
  }
  const int id = static_cast<int>(nodes_.size());
  nodes_.push_back({parent, std::move(step), line});
  hashes_.push_back(hash);
  by_hash_.emplace(hash, id);
  return id;
}

std::string JsonLineMap::path_of(int node) const {
  std::vector<int> chain;
  for (int at = node; at >= 0; at = nodes_[static_cast<std::size_t>(at)].parent) {
    chain.push_back(at);
  }
  std::string path;
  for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
    path += nodes_[static_cast<std::size_t>(*it)].step;
  }
  return path;
}

JsonLineMap::JsonLineMap(std::string_view text) {
  Scanner scanner(text);
  std::vector<OpenValue> open;
  int node = -1;  // the node of the value the scanner reads next; -1 before the document

  // A member's step: ".key", or "key" at the top, as member_path writes it.
  const auto member_step = [&](std::string key) {
    const Node& parent = nodes_[static_cast<std::size_t>(open.back().node)];
    return parent.parent < 0 && parent.step.empty() ? key : "." + key;
  };
  // Reads a member's key and colon; false when the text is malformed there.
  const auto read_key = [&]() {
    scanner.skip_whitespace();
    if (scanner.peek() != '"') return false;
    const int key_line = scanner.line();
    node = child(open.back().node, member_step(scanner.read_string()), key_line);
    // The last of duplicate keys wins, as in nlohmann's DOM.
    nodes_[static_cast<std::size_t>(node)].line = key_line;
    scanner.skip_whitespace();
    if (scanner.peek() != ':') return false;
    scanner.advance();
    return true;
  };

  while (true) {
    // A value starts here.
    scanner.skip_whitespace();
    if (scanner.at_end()) return;
    if (node < 0) node = child(-1, "", scanner.line());  // the document itself
    const char c = scanner.peek();
    bool value_ended = true;
    if (c == '{' || c == '[') {
      scanner.advance();
      open.push_back({node, c == '[', 0});
      scanner.skip_whitespace();
      const char close = c == '[' ? ']' : '}';
      if (scanner.peek() == close) {
        scanner.advance();
        open.pop_back();
      } else if (c == '[') {
        if (scanner.at_end()) return;  // an element is recorded only when its value starts
        node = child(open.back().node, index_step(0), scanner.line());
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
          scanner.skip_whitespace();
          if (scanner.at_end()) return;
          node = child(parent.node, index_step(++parent.next_index), scanner.line());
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
  // The hash of every prefix of the path, in one pass.
  std::vector<std::uint64_t> prefix_hash(path.size() + 1);
  prefix_hash[0] = kEmptyPathHash;
  for (std::size_t i = 0; i < path.size(); ++i) {
    prefix_hash[i + 1] = extend_hash(prefix_hash[i], path.substr(i, 1));
  }
  while (!path.empty()) {
    const auto [first, last] = by_hash_.equal_range(prefix_hash[path.size()]);
    for (auto it = first; it != last; ++it) {
      if (path_of(it->second) == path) return nodes_[static_cast<std::size_t>(it->second)].line;
    }
    // The enclosing value: drop the last "[index]" or ".key".
    const std::size_t cut = path.back() == ']' ? path.rfind('[') : path.find_last_of(".[");
    if (cut == std::string_view::npos) return 0;
    path = path.substr(0, cut);
  }
  return 0;
}

}  // namespace ctrlbench
