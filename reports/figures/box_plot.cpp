#include "reports/figures/box_plot.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "reports/axis_ticks.hpp"
#include "reports/comparison_table.hpp"
#include "reports/figures/chart.hpp"
#include "reports/table_formats.hpp"

namespace ctrlbench {
namespace {

constexpr double kBoxPlotWidth = 640.0;
constexpr double kBoxLabelWidth = 150.0;
constexpr double kBoxRight = 16.0;
constexpr double kBoxTop = 30.0;
constexpr double kBoxRow = 26.0;
constexpr double kBoxAxisBelow = 38.0;

}  // namespace

std::string box_plot_svg(const std::string& title, const std::string& label,
                         const std::vector<BoxGroup>& groups, const std::string& alt) {
  std::vector<BoxSummary> summaries;
  double low = INFINITY, high = -INFINITY;
  for (const auto& group : groups) {
    summaries.push_back(group.values.empty() ? BoxSummary{} : box_summary(group.values));
    for (const double v : group.values) {
      low = std::min(low, v);
      high = std::max(high, v);
    }
  }
  if (!(low <= high)) low = 0.0, high = 1.0;
  if (high - low <= 1e-300) low -= 1.0, high += 1.0;
  const double pad = 0.04 * (high - low);
  low -= pad;
  high += pad;
  const double plot_w = kBoxPlotWidth - kBoxLabelWidth - kBoxRight;
  const double height = kBoxTop + kBoxRow * static_cast<double>(groups.size()) + kBoxAxisBelow;
  const auto px = [&](double v) { return kBoxLabelWidth + (v - low) / (high - low) * plot_w; };

  std::string out = fmt::format(
      "<svg class=\"box-plot\" xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 {0:.0f} "
      "{1:.0f}\" width=\"{0:.0f}\" height=\"{1:.0f}\" role=\"img\" aria-label=\"{2}\" "
      "font-family=\"sans-serif\" font-size=\"11\"><title>{2}</title>\n<text x=\"{3:.1f}\" "
      "y=\"18\" font-size=\"13\" font-weight=\"bold\" text-anchor=\"middle\">{4}</text>\n",
      kBoxPlotWidth, height, html_escape(alt), kBoxLabelWidth + plot_w / 2, html_escape(title));
  const double step = round_step(high - low, 5);
  const double bottom = kBoxTop + kBoxRow * static_cast<double>(groups.size());
  for (double t = std::ceil(low / step) * step; t <= high; t += step) {
    out += fmt::format(
        "<line x1=\"{0:.1f}\" x2=\"{0:.1f}\" y1=\"{1:.1f}\" y2=\"{2:.1f}\" stroke=\"#e4e4e4\"/>"
        "<text x=\"{0:.1f}\" y=\"{3:.1f}\" text-anchor=\"middle\">{4}</text>\n",
        px(t), kBoxTop, bottom, bottom + 14, axis_tick_text(std::abs(t) < 1e-9 * step ? 0.0 : t));
  }
  out += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"middle\">{}</text>\n",
                     kBoxLabelWidth + plot_w / 2, bottom + 30, html_escape(label));
  for (std::size_t g = 0; g < groups.size(); ++g) {
    const BoxSummary& s = summaries[g];
    const double mid = kBoxTop + kBoxRow * (static_cast<double>(g) + 0.5);
    const std::string color(series_color(g));
    out += fmt::format("<g><title>{}: {}</title>\n", html_escape(groups[g].label),
                       s.count == 0
                           ? std::string("no values")
                           : fmt::format("{} values, median {}, quartiles {} to {}, "
                                         "whiskers {} to {}, {} beyond",
                                         s.count, round_for_table(s.median), round_for_table(s.q1),
                                         round_for_table(s.q3), round_for_table(s.low_whisker),
                                         round_for_table(s.high_whisker), s.outliers.size()));
    out += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"end\">{}</text>\n",
                       kBoxLabelWidth - 8, mid + (groups[g].note.empty() ? 4.0 : -1.0),
                       html_escape(groups[g].label));
    if (!groups[g].note.empty()) {
      out += fmt::format(
          "<text x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"end\" font-size=\"9\" "
          "fill=\"#555\">{}</text>\n",
          kBoxLabelWidth - 8, mid + 10, html_escape(groups[g].note));
    }
    if (s.count > 0) {
      out += fmt::format(
          "<line x1=\"{0:.1f}\" x2=\"{1:.1f}\" y1=\"{2:.1f}\" y2=\"{2:.1f}\" stroke=\"#333\"/>\n"
          "<rect x=\"{3:.1f}\" y=\"{4:.1f}\" width=\"{5:.1f}\" height=\"{6:.1f}\" fill=\"{7}\" "
          "fill-opacity=\"0.35\" stroke=\"{7}\" stroke-width=\"1.5\"/>\n"
          "<line x1=\"{8:.1f}\" x2=\"{8:.1f}\" y1=\"{4:.1f}\" y2=\"{9:.1f}\" stroke=\"#000\" "
          "stroke-width=\"2\"/>\n",
          px(s.low_whisker), px(s.high_whisker), mid, px(s.q1), mid - 8,
          std::max(1.0, px(s.q3) - px(s.q1)), 16.0, color, px(s.median), mid + 8);
      for (const double v : s.outliers) {
        out += fmt::format("<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"2\" fill=\"{}\"/>", px(v), mid,
                           color);
      }
    }
    out += "</g>\n";
  }
  return out + "</svg>";
}

}  // namespace ctrlbench
