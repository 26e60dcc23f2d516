#include "reports/convergence_figure.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <fmt/format.h>

#include "reports/comparison_table.hpp"
#include "reports/table_formats.hpp"

namespace ctrlbench {
namespace {

constexpr double kWidth = 640.0, kHeight = 260.0;
constexpr double kLeft = 70.0, kRight = 20.0, kTop = 30.0, kBottom = 40.0;

}  // namespace

std::string convergence_svg(const std::vector<std::optional<double>>& convergence,
                            std::uint64_t local_start, const std::string& title) {
  const auto n = static_cast<long long>(convergence.size());
  std::vector<std::pair<long long, double>> points;  // (evaluation, best objective), 1-based
  for (long long k = 0; k < n; ++k) {
    const auto& v = convergence[static_cast<std::size_t>(k)];
    if (v) points.emplace_back(k + 1, *v);
  }
  std::string out = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0}\" height=\"{1}\" viewBox=\"0 0 {0} "
      "{1}\" font-family=\"sans-serif\" font-size=\"12\">\n"
      "<text x=\"{2}\" y=\"18\" font-size=\"14\">{3}</text>\n",
      kWidth, kHeight, kLeft, html_escape(title));
  const double plot_w = kWidth - kLeft - kRight, plot_h = kHeight - kTop - kBottom;
  out += fmt::format(
      "<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"none\" stroke=\"#444\"/>\n", kLeft,
      kTop, plot_w, plot_h);
  out += fmt::format(
      "<text x=\"{}\" y=\"{}\" text-anchor=\"middle\">evaluation</text>\n"
      "<text x=\"{}\" y=\"{}\" text-anchor=\"end\">1</text>\n"
      "<text x=\"{}\" y=\"{}\" text-anchor=\"end\">{}</text>\n",
      kLeft + plot_w / 2, kHeight - 8, kLeft + 4, kHeight - kBottom + 16, kLeft + plot_w,
      kHeight - kBottom + 16, n);
  if (points.empty()) {
    out += fmt::format(
        "<text x=\"{}\" y=\"{}\" text-anchor=\"middle\">no feasible evaluation</text>\n</svg>\n",
        kLeft + plot_w / 2, kTop + plot_h / 2);
    return out;
  }
  double low = std::numeric_limits<double>::infinity(), high = -low;
  for (const auto& [k, v] : points) {
    low = std::min(low, v);
    high = std::max(high, v);
  }
  const bool log_scale = low > 0.0 && high / low > 10.0;
  const auto scaled = [&](double v) { return log_scale ? std::log10(v) : v; };
  double y_low = scaled(low), y_high = scaled(high);
  if (y_high - y_low < 1e-12 * std::max(1.0, std::abs(y_high))) {  // flat: give it a band
    y_low -= 0.5 * std::max(1e-12, std::abs(y_low));
    y_high += 0.5 * std::max(1e-12, std::abs(y_high));
  }
  const auto x_of = [&](double k) {
    return kLeft + (n <= 1 ? 0.5 : (k - 1.0) / static_cast<double>(n - 1)) * plot_w;
  };
  const auto y_of = [&](double v) {
    return kTop + (1.0 - (scaled(v) - y_low) / (y_high - y_low)) * plot_h;
  };
  // The best so far only falls: a step line, horizontal until the next improvement.
  std::string path;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double x = x_of(static_cast<double>(points[i].first));
    const double y = y_of(points[i].second);
    if (i == 0) {
      path += fmt::format("M{:.2f},{:.2f}", x, y);
    } else {
      path += fmt::format(" H{:.2f} V{:.2f}", x, y);
    }
  }
  path += fmt::format(" H{:.2f}", x_of(static_cast<double>(n)));
  out +=
      fmt::format("<path d=\"{}\" fill=\"none\" stroke=\"#1f5fa8\" stroke-width=\"2\"/>\n", path);
  if (local_start > 0) {
    const double x = x_of(static_cast<double>(local_start));
    out += fmt::format(
        "<line x1=\"{0:.2f}\" y1=\"{1}\" x2=\"{0:.2f}\" y2=\"{2}\" stroke=\"#888\" "
        "stroke-dasharray=\"4 3\"/>\n<text x=\"{3:.2f}\" y=\"{4}\" fill=\"#666\">local</text>\n",
        x, kTop, kTop + plot_h, x + 4, kTop + 14);
  }
  out += fmt::format(
      "<text x=\"{}\" y=\"{}\" text-anchor=\"end\">{}</text>\n"
      "<text x=\"{}\" y=\"{}\" text-anchor=\"end\">{}</text>\n"
      "<text x=\"14\" y=\"{}\" transform=\"rotate(-90 14 {})\" text-anchor=\"middle\">best "
      "feasible objective{}</text>\n</svg>\n",
      kLeft - 6, kTop + 10, round_for_table(high), kLeft - 6, kTop + plot_h, round_for_table(low),
      kTop + plot_h / 2, kTop + plot_h / 2, log_scale ? " (log)" : "");
  return out;
}

std::vector<std::pair<std::string, std::string>> tuning_convergence_figures(
    const TunedFile& tuned) {
  std::vector<std::pair<std::string, std::string>> figures;
  for (const auto& section : tuned.sections) {
    for (const auto& controller : section.controllers) {
      figures.emplace_back(
          fmt::format("convergence-{}-{}.svg", section.id, controller.type),
          convergence_svg(controller.convergence, controller.local_from_evaluation,
                          fmt::format("{} in {}: convergence", controller.type, section.id)));
    }
  }
  return figures;
}

}  // namespace ctrlbench
