#include "reports/web/key_value_table.hpp"

#include <fmt/format.h>

#include "core/support/printable_text.hpp"
#include "reports/table_formats.hpp"

namespace ctrlbench {
namespace {

using Json = nlohmann::json;

bool is_flat_list(const Json& value) {
  if (!value.is_array()) return false;
  for (const auto& item : value) {
    if (item.is_object() || item.is_array()) return false;
  }
  return true;
}

std::string cell_text(const Json& value) {
  if (value.is_string()) return value.get<std::string>();
  if (value.is_null()) return "null";
  if (!value.is_array()) return value.dump();
  std::string out = "[";
  for (std::size_t i = 0; i < value.size(); ++i) {
    if (i > 0) out += ", ";
    out += cell_text(value[i]);
  }
  return out + "]";
}

void rows(const Json& value, const std::string& path, std::string& out) {
  if (value.is_object() && !value.empty()) {
    for (const auto& [key, member] : value.items()) {
      rows(member, path.empty() ? key : path + "." + key, out);
    }
    return;
  }
  if (value.is_array() && !value.empty() && !is_flat_list(value)) {
    for (std::size_t i = 0; i < value.size(); ++i)
      rows(value[i], fmt::format("{}[{}]", path, i), out);
    return;
  }
  out += fmt::format("<tr><th scope=\"row\">{}</th><td>{}</td></tr>\n",
                     html_escape(printable(path)), html_escape(printable(cell_text(value))));
}

}  // namespace

std::string key_value_table(const Json& object, const std::string& caption) {
  std::string out = "<div class=\"table-wrap\"><table class=\"key-value\">\n";
  if (!caption.empty()) out += "<caption>" + html_escape(caption) + "</caption>\n";
  out +=
      "<thead><tr><th scope=\"col\">member</th><th "
      "scope=\"col\">value</th></tr></thead>\n<tbody>\n";
  rows(object, "", out);
  return out + "</tbody>\n</table></div>\n";
}

}  // namespace ctrlbench
