#include "reports/figures/figure_sheet.hpp"

#include <algorithm>
#include <stdexcept>
#include <utility>

#include <fmt/format.h>

#include "reports/table_formats.hpp"

namespace ctrlbench {
namespace {

constexpr double kTitleHeight = 28.0;

/// The value of attribute `name` on the root element of `svg`.
double root_attribute(const std::string& svg, const std::string& name) {
  const std::size_t root = svg.find("<svg");
  const std::size_t end = svg.find('>', root);
  const std::string needle = " " + name + "=\"";
  const std::size_t at = svg.find(needle, root);
  if (root == std::string::npos || at == std::string::npos || at > end) {
    throw std::logic_error("a figure panel's root <svg> has no " + name);
  }
  return std::stod(svg.substr(at + needle.size()));
}

}  // namespace

std::string figure_sheet_svg(const std::string& title, const std::vector<std::string>& panels,
                             std::size_t columns) {
  columns = std::max<std::size_t>(1, std::min(columns, panels.size()));
  std::vector<std::pair<double, double>> sizes;
  double cell_width = 0.0;
  for (const auto& panel : panels) {
    sizes.emplace_back(root_attribute(panel, "width"), root_attribute(panel, "height"));
    cell_width = std::max(cell_width, sizes.back().first);
  }
  std::string body;
  double y = kTitleHeight;
  for (std::size_t row = 0; row * columns < panels.size(); ++row) {
    double row_height = 0.0;
    for (std::size_t c = 0; c < columns && row * columns + c < panels.size(); ++c) {
      const std::size_t i = row * columns + c;
      body += fmt::format("<g transform=\"translate({:.0f} {:.0f})\">\n{}\n</g>\n",
                          static_cast<double>(c) * cell_width, y, panels[i]);
      row_height = std::max(row_height, sizes[i].second);
    }
    y += row_height;
  }
  const double width = std::max(cell_width * static_cast<double>(columns), 320.0);
  return fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 {0:.0f} {1:.0f}\" width=\"{0:.0f}\" "
      "height=\"{1:.0f}\" font-family=\"sans-serif\" font-size=\"11\"><title>{2}</title>\n"
      "<rect width=\"{0:.0f}\" height=\"{1:.0f}\" fill=\"#ffffff\"/>\n"
      "<text x=\"{3:.0f}\" y=\"19\" font-size=\"14\" font-weight=\"bold\" "
      "text-anchor=\"middle\">{2}</text>\n{4}</svg>\n",
      width, y, html_escape(title), width / 2, body);
}

}  // namespace ctrlbench
