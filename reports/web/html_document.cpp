#include "reports/web/html_document.hpp"

#include <fmt/format.h>

#include "reports/table_formats.hpp"
#include "reports/web/web_assets.hpp"

namespace ctrlbench {
namespace {

std::string nav_list(const std::vector<NavLink>& links) {
  if (links.empty()) return {};
  std::string out = "<ul>\n";
  for (const auto& link : links) {
    out += fmt::format("<li><a href=\"#{}\">{}</a>{}</li>\n", html_escape(link.anchor),
                       html_escape(link.label), nav_list(link.children));
  }
  return out + "</ul>\n";
}

}  // namespace

std::string element_id(const std::string& prefix, const std::string& text) {
  std::string out = prefix;
  for (const char c : text) {
    const bool kept = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                      c == '-' || c == '_' || c == '.';
    out += kept ? c : '_';
  }
  return out;
}

std::string html_document(const std::string& title, const std::vector<NavLink>& nav,
                          const std::vector<PageFilter>& filters, const std::string& body) {
  std::string filter_html;
  for (const auto& filter : filters) {
    if (filter.values.size() < 2) continue;
    filter_html += fmt::format(
        "<label for=\"filter-{0}\">Show {0}</label><select id=\"filter-{0}\"><option "
        "value=\"\">all</option>",
        html_escape(filter.kind));
    for (const auto& value : filter.values) {
      filter_html += fmt::format("<option>{}</option>", html_escape(value));
    }
    filter_html += "</select>\n";
  }
  if (!filter_html.empty())
    filter_html = "<div class=\"filters\" hidden>\n" + filter_html + "</div>\n";
  return fmt::format(
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
      "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
      "<title>{0}</title>\n<style>{1}\n{2}</style>\n"
      // Set before the body is drawn, so a figure's static form never flashes where a chart
      // will be.
      "<script>document.documentElement.classList.add(\"js\");</script>\n</head>\n<body>\n"
      "<div class=\"layout\">\n<nav class=\"sidebar\" aria-label=\"sections\">\n<h2>{0}</h2>\n"
      "{3}{4}</nav>\n<main>\n{5}</main>\n</div>\n"
      "<script>{6}</script>\n<script>{7}</script>\n</body>\n</html>\n",
      html_escape(title), uplot_style, page_style, filter_html, nav_list(nav), body, uplot_script,
      page_script);
}

}  // namespace ctrlbench
