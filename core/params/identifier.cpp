#include "core/params/identifier.hpp"

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/support/printable_text.hpp"

namespace ctrlbench {
namespace {

bool is_alphanumeric(char c) {
  return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9');
}

bool is_name_character(char c) { return is_alphanumeric(c) || c == '.' || c == '_' || c == '-'; }

}  // namespace

std::string name_problem(std::string_view name, NameKind kind) {
  if (name.empty()) return "it is empty";
  if (name.size() > kMaxNameLength) {
    return fmt::format("it is {} bytes long, more than the limit of {}", name.size(),
                       kMaxNameLength);
  }
  for (std::size_t i = 0; i < name.size(); ++i) {
    if (!is_name_character(name[i])) {
      return fmt::format("byte {} is '{}'", i + 1, printable(name.substr(i, 1)));
    }
  }
  // "..", ".hidden" or "-rf" as a folder or file name: a name starts with a letter or a digit.
  if (kind == NameKind::kName && !is_alphanumeric(name.front())) {
    return fmt::format("it starts with '{}'", name.front());
  }
  return {};
}

void require_name(std::string_view name, const std::string& json_path, std::string_view what,
                  NameKind kind) {
  const std::string problem = name_problem(name, kind);
  if (problem.empty()) return;
  throw InputError(
      "", json_path,
      fmt::format("'{}' is not a valid {}: {}; allowed: 1 to {} letters, digits, '.', '_', '-'{}",
                  printable_excerpt(name), what, problem, kMaxNameLength,
                  kind == NameKind::kName ? ", starting with a letter or a digit" : ""));
}

std::string name_safe(std::string_view text) {
  std::string out(text);
  for (char& c : out) {
    if (!is_name_character(c)) c = '_';
  }
  return out;
}

}  // namespace ctrlbench
