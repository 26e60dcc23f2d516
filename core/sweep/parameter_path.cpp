#include "core/sweep/parameter_path.hpp"

#include <cctype>

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/support/printable_text.hpp"

namespace ctrlbench {

namespace {
using Json = nlohmann::json;
}  // namespace

namespace {

bool is_name_char(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_' || c == '-';
}

}  // namespace

ParameterPath ParameterPath::parse(const std::string& text, const std::string& json_path) {
  ParameterPath path;
  path.text_ = text;
  const auto fail = [&](const std::string& why) {
    return InputError("", json_path,
                      fmt::format("'{}' is not a parameter path ({}); write members with '.' and "
                                  "elements with [index], as in controller.params.kappa or "
                                  "initial_state.q[0]",
                                  printable_excerpt(text), why));
  };
  std::size_t i = 0;
  while (i < text.size()) {
    if (text[i] == '[') {
      const std::size_t close = text.find(']', i);
      if (close == std::string::npos) throw fail("'[' without ']'");
      const std::string digits = text.substr(i + 1, close - i - 1);
      if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos) {
        throw fail("an index must be a whole number");
      }
      // Checked, digit by digit (a longer index would overflow).
      if (digits.size() > kMaxIndexDigits) {
        throw fail(fmt::format("an index has at most {} digits", kMaxIndexDigits));
      }
      std::size_t index = 0;
      for (const char digit : digits) index = index * 10 + static_cast<std::size_t>(digit - '0');
      path.steps_.emplace_back(index);
      i = close + 1;
      if (i < text.size() && text[i] == '.') ++i;
      continue;
    }
    std::size_t end = i;
    while (end < text.size() && is_name_char(text[end])) ++end;
    if (end == i) throw fail(fmt::format("unexpected '{}' at position {}", text[i], i));
    path.steps_.emplace_back(text.substr(i, end - i));
    i = end;
    if (i < text.size() && text[i] == '.') {
      ++i;
      if (i == text.size()) throw fail("it ends with '.'");
    } else if (i < text.size() && text[i] != '[') {
      throw fail(fmt::format("unexpected '{}' at position {}", text[i], i));
    }
  }
  if (path.steps_.empty()) throw fail("it is empty");
  return path;
}

const Json* ParameterPath::find(const Json& document) const {
  const Json* at = &document;
  for (const Step& step : steps_) {
    if (const auto* key = std::get_if<std::string>(&step)) {
      if (!at->is_object()) return nullptr;
      const auto it = at->find(*key);
      if (it == at->end()) return nullptr;
      at = &*it;
    } else {
      const std::size_t index = std::get<std::size_t>(step);
      if (!at->is_array() || index >= at->size()) return nullptr;
      at = &(*at)[index];
    }
  }
  return at;
}

void ParameterPath::assign(Json& document, Json value, const Json& fallback,
                           const std::string& json_path) const {
  Json* at = &document;
  const Json* source = &fallback;  // the same place in the resolved run, while it exists
  for (std::size_t k = 0; k < steps_.size(); ++k) {
    if (const auto* key = std::get_if<std::string>(&steps_[k])) {
      if (at->is_null()) *at = Json::object();
      if (!at->is_object()) {
        throw InputError(
            "", json_path,
            fmt::format("cannot set '{}': the value before '{}' is not an object", text_, *key));
      }
      source = source != nullptr && source->is_object() && source->contains(*key)
                   ? &source->at(*key)
                   : nullptr;
      at = &(*at)[*key];
    } else {
      const std::size_t index = std::get<std::size_t>(steps_[k]);
      if (!at->is_array() && source != nullptr && source->is_array()) *at = *source;
      if (!at->is_array() || index >= at->size()) {
        throw InputError(
            "", json_path,
            fmt::format("cannot set '{}': there is no element [{}] to set", text_, index));
      }
      source = source != nullptr && source->is_array() && index < source->size() ? &(*source)[index]
                                                                                 : nullptr;
      at = &(*at)[index];
    }
  }
  *at = std::move(value);
}

}  // namespace ctrlbench
