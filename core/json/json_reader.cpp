#include "core/json/json_reader.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <string_view>

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/json/json_path.hpp"
#include "core/support/available_memory.hpp"
#include "core/support/nearest_name.hpp"
#include "core/support/printable_text.hpp"

namespace ctrlbench {

namespace {

/// The line (from 1) of byte `offset` of `text`.
int line_at(std::string_view text, std::size_t offset) {
  offset = std::min(offset, text.size());
  return 1 +
         static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(offset), '\n'));
}

/// One pass over the text outside its strings, calling `visit(offset)` at each structural byte
/// and at the first byte of each literal; stops when `visit` returns true. Linear in the text.
template <typename Visit>
void scan_outside_strings(std::string_view text, Visit&& visit) {
  bool in_string = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (c == '\\') {
        ++i;
      } else if (c == '"') {
        in_string = false;
      }
      continue;
    }
    if (c == '"') {
      in_string = true;
    } else if (visit(i)) {
      return;
    }
  }
}

/// The line where nesting first goes deeper than `limit`.
int line_of_excess_depth(std::string_view text, int limit) {
  int depth = 0;
  int line = 0;
  scan_outside_strings(text, [&](std::size_t i) {
    const char c = text[i];
    if (c == '{' || c == '[') {
      if (++depth > limit) {
        line = line_at(text, i);
        return true;
      }
    } else if (c == '}' || c == ']') {
      --depth;
    }
    return false;
  });
  return line;
}

/// The line of the first number too large for a double ("1e400"), 0 when there is none.
int line_of_overflowing_number(std::string_view text) {
  int line = 0;
  bool previous_was_number = false;
  scan_outside_strings(text, [&](std::size_t i) {
    const char c = text[i];
    const bool starts_number = c == '-' || (c >= '0' && c <= '9');
    if (starts_number && !previous_was_number) {
      std::size_t end = i;
      while (end < text.size() && std::strchr("+-.eE0123456789", text[end]) != nullptr) ++end;
      const std::string token(text.substr(i, end - i));
      errno = 0;
      const double x = std::strtod(token.c_str(), nullptr);
      if (errno == ERANGE && std::isinf(x)) {
        line = line_at(text, i);
        return true;
      }
    }
    previous_was_number = starts_number || c == '.' || c == 'e' || c == 'E' || c == '+';
    return false;
  });
  return line;
}

/// nlohmann's parse message with the input it quotes cut to 64 bytes, as every echo of input
/// is: what it read ("last read: '...'", the whole line so far) or the number that overflowed
/// ("number overflow parsing '1000...'").
std::string with_excerpt_cut(const std::string& message) {
  std::size_t start = std::string::npos;
  std::size_t quoted = 0;
  for (const std::string_view quote :
       {std::string_view("last read: '"), std::string_view("parsing '")}) {
    start = message.find(quote);
    if (start != std::string::npos) {
      quoted = start + quote.size();
      break;
    }
  }
  if (start == std::string::npos) return printable_excerpt(message, 256);
  const auto end = message.rfind('\'');
  const std::string_view text(message);
  const auto input = text.substr(quoted, end > quoted ? end - quoted : std::string::npos);
  const auto rest = end > quoted ? text.substr(end) : std::string_view();
  return fmt::format("{}{}{}", text.substr(0, quoted), printable_excerpt(input), rest);
}

/// Bytes a parsed value may take at most, with its share of an object's tree node and key or of
/// an array's spare capacity (measured: 168 bytes a value on a 14.9 MB report, its text apart).
constexpr std::uintmax_t kJsonBytesPerValue = 256;

/// Documents whose bound is below this are parsed without asking for the memory first.
constexpr std::uintmax_t kMemoryCheckedFrom = std::uintmax_t{16} << 20U;

/// An upper bound of the bytes nlohmann::json takes to parse `text`: the text and a copy, and
/// kJsonBytesPerValue per value. Every value but the first of an array or object follows a
/// comma, and every array or object opens with a bracket: together at least the values there are.
std::uintmax_t json_memory_bound(std::string_view text) {
  std::uintmax_t values = 1;
  scan_outside_strings(text, [&](std::size_t i) {
    const char c = text[i];
    if (c == ',' || c == '[' || c == '{') ++values;
    return false;
  });
  return 2 * static_cast<std::uintmax_t>(text.size()) + values * kJsonBytesPerValue;
}

/// nlohmann's message without its "[json.exception.parse_error.101] " prefix.
std::string without_exception_id(const std::string& what) {
  const auto bracket = what.find("] ");
  return bracket == std::string::npos ? what : what.substr(bracket + 2);
}

}  // namespace

nlohmann::json parse_json_text(const std::string& text, const std::string& file) {
  struct TooDeep {};
  const nlohmann::json::parser_callback_t refuse_deep_nesting =
      [](int depth, nlohmann::json::parse_event_t event, nlohmann::json& /*parsed*/) {
        // depth counts from 0 at the document: the object or array that opens at depth d is
        // the (d+1)-th level.
        if ((event == nlohmann::json::parse_event_t::object_start ||
             event == nlohmann::json::parse_event_t::array_start) &&
            depth >= kMaxJsonDepth) {
          throw TooDeep{};
        }
        return true;
      };
  // Before the parse: one that runs out of memory cannot unwind
  // (core/support/available_memory.hpp). A small document (a suite, a results or history record) is
  // not worth the two reads of /proc that asking costs: it is parsed line by line in files of
  // thousands of lines.
  if (const std::uintmax_t bound = json_memory_bound(text); bound > kMemoryCheckedFrom) {
    require_available_memory(bound, file,
                             fmt::format("reading this {}-byte JSON file", text.size()));
  }
  try {
    return nlohmann::json::parse(text, refuse_deep_nesting);
  } catch (const TooDeep&) {
    throw InputError(file, "",
                     fmt::format("malformed JSON: arrays and objects nested deeper than {} "
                                 "levels; allowed: at most {} levels",
                                 kMaxJsonDepth, kMaxJsonDepth),
                     line_of_excess_depth(text, kMaxJsonDepth));
  } catch (const nlohmann::json::parse_error& error) {
    // error.byte is the 1-based offset of the last byte read.
    throw InputError(file, "",
                     "malformed JSON: " + with_excerpt_cut(without_exception_id(error.what())),
                     line_at(text, error.byte == 0 ? 0 : error.byte - 1));
  } catch (const nlohmann::json::exception& error) {
    // A number too large for a double (out_of_range.406) carries no position: find it.
    throw InputError(file, "",
                     "malformed JSON: " + with_excerpt_cut(without_exception_id(error.what())) +
                         "; allowed: numbers within +-1.8e308",
                     line_of_overflowing_number(text));
  }
}

std::string json_type_name(const nlohmann::json& value) {
  switch (value.type()) {
    case nlohmann::json::value_t::null:
      return "null";
    case nlohmann::json::value_t::object:
      return "object";
    case nlohmann::json::value_t::array:
      return "array";
    case nlohmann::json::value_t::string:
      return "string";
    case nlohmann::json::value_t::boolean:
      return "boolean";
    case nlohmann::json::value_t::number_integer:
    case nlohmann::json::value_t::number_unsigned:
    case nlohmann::json::value_t::number_float:
      return "number";
    default:
      return "binary";
  }
}

void require_object(const nlohmann::json& value, const std::string& path) {
  if (!value.is_object()) {
    throw InputError("", path, "expected an object, got " + json_type_name(value));
  }
}

void reject_unknown_keys(const nlohmann::json& object, const std::string& path,
                         const std::vector<std::string>& allowed) {
  for (const auto& [key, value] : object.items()) {
    if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;
    throw InputError("", member_path(path, key),
                     "unknown key '" + printable_excerpt(key) + "'" + did_you_mean(key, allowed) +
                         "; allowed keys: " + join_names(allowed));
  }
}

const nlohmann::json& require_member(const nlohmann::json& object, const std::string& path,
                                     const std::string& key) {
  const auto it = object.find(key);
  if (it == object.end()) throw InputError("", path, "missing required key '" + key + "'");
  return *it;
}

bool read_boolean(const nlohmann::json& value, const std::string& path) {
  if (!value.is_boolean()) {
    throw InputError("", path, "expected true or false, got " + json_type_name(value));
  }
  return value.get<bool>();
}

std::string read_string(const nlohmann::json& value, const std::string& path) {
  if (!value.is_string()) {
    throw InputError("", path, "expected a string, got " + json_type_name(value));
  }
  return value.get<std::string>();
}

std::size_t read_choice(const nlohmann::json& value, const std::string& path,
                        const std::vector<std::string>& choices) {
  const std::string s = read_string(value, path);
  const auto it = std::find(choices.begin(), choices.end(), s);
  if (it == choices.end()) {
    throw InputError(
        "", path,
        fmt::format("'{}' is not an allowed value{}; allowed: {}", printable_excerpt(s),
                    did_you_mean(s, choices), join_names(choices)));
  }
  return static_cast<std::size_t>(it - choices.begin());
}

}  // namespace ctrlbench
