#include "reports/budget_front.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>

#include <fmt/format.h>

#include "reports/axis_ticks.hpp"
#include "reports/table_formats.hpp"
#include "reports/tuning_table.hpp"

namespace ctrlbench {
namespace {

constexpr double kFrontWidth = 760.0, kFrontHeight = 380.0;
constexpr double kFrontLeft = 80.0, kFrontRight = 170.0, kFrontTop = 34.0, kFrontBottom = 48.0;

/// Okabe and Ito's colour-blind-safe palette (its yellow darkened to Tol's high-contrast
/// yellow, which white paper swallows), then dashes for the curves beyond it.
constexpr const char* kPalette[] = {"#0072B2", "#E69F00", "#009E73", "#D55E00",
                                    "#CC79A7", "#56B4E9", "#997700", "#000000"};
constexpr std::size_t kPaletteSize = sizeof(kPalette) / sizeof(kPalette[0]);

/// One controller's point at one bound.
struct FrontSample {
  double bound = 0.0;
  double test = 0.0;  ///< NaN when a test case failed
  double low = 0.0, high = 0.0;
  bool feasible = false;
};

/// A linear or logarithmic axis over [low, high].
struct Axis {
  double low = 0.0, high = 1.0;
  bool log = false;
  double scaled(double v) const { return log ? std::log10(v) : v; }
  double fraction(double v) const {
    return (scaled(v) - scaled(low)) / (scaled(high) - scaled(low));
  }
};

Axis axis_over(double low, double high) {
  Axis axis{low, high, low > 0.0 && high / low > 10.0};
  if (!(axis.high > axis.low)) {  // one value: give it a band
    const double pad = std::max(1e-12, 0.1 * std::abs(low));
    axis.low -= pad;
    axis.high += pad;
    axis.log = false;
  } else if (!axis.log) {
    const double pad = 0.05 * (high - low);
    axis.low = low - pad;
    axis.high = high + pad;
  }
  return axis;
}

/// The objective as the axis names it: "mean itae" for one term of weight 1, else "objective".
std::string objective_label(const TunedSection& section) {
  const auto& terms = section.objective;
  if (terms.size() == 1 && terms[0].weight == 1.0)
    return terms[0].aggregate + " " + terms[0].metric;
  return "objective";
}

/// Where an axis gets a labelled tick: 1, 2 and 5 times each power of ten on a log axis (only
/// the powers when it spans three decades or more), five even steps on a linear one.
std::vector<double> ticks_of(const Axis& axis) {
  std::vector<double> ticks;
  if (!axis.log) {
    for (int i = 0; i <= 4; ++i) ticks.push_back(axis.low + (axis.high - axis.low) * i / 4.0);
    return ticks;
  }
  return decade_ticks(axis.low, axis.high);
}

}  // namespace

std::vector<std::string> budget_front_ids(const TunedFile& tuned) {
  std::vector<std::string> ids;
  for (const auto& section : tuned.sections) {
    if (!section.front) continue;
    if (std::find(ids.begin(), ids.end(), section.front->id) == ids.end()) {
      ids.push_back(section.front->id);
    }
  }
  return ids;
}

std::vector<const TunedSection*> budget_front_points(const TunedFile& tuned,
                                                     const std::string& id) {
  std::vector<const TunedSection*> points;
  for (const auto& section : tuned.sections) {
    if (section.front && section.front->id == id) points.push_back(&section);
  }
  std::sort(points.begin(), points.end(), [](const TunedSection* a, const TunedSection* b) {
    return a->front->at_most < b->front->at_most;
  });
  return points;
}

ComparisonTable budget_front_table(const TunedFile& tuned, const std::string& id) {
  const auto points = budget_front_points(tuned, id);
  ComparisonTable table;
  if (points.empty()) return table;
  const TunedFrontPoint& front = *points.front()->front;
  const std::string& metric = front.metric;
  const std::size_t budget = front.budget;
  table.columns = {{"controller", "", false},
                   {fmt::format("bound on {}", metric), "", true},
                   {"feasible on training cases", "", false},
                   {"train objective", "", true},
                   {"test objective", "", true},
                   {"95 % interval", "", false},
                   {fmt::format("train {}", metric), "", true},
                   {fmt::format("test {}", metric), "", true},
                   {"held on test cases", "", false},
                   {"evaluations", "", true}};
  // Controllers in the order of the first point; each down its bounds.
  for (const auto& first : points.front()->controllers) {
    for (const TunedSection* point : points) {
      const auto& controllers = point->controllers;
      const auto entry =
          std::find_if(controllers.begin(), controllers.end(),
                       [&](const TunedController& c) { return c.type == first.type; });
      if (entry == controllers.end()) continue;
      const TunedHeldOut& test = entry->tuned;
      const auto& interval = test.objective_interval;
      table.rows.push_back(
          {{first.type},
           number_cell(point->front->at_most),
           {entry->feasible ? "yes" : "no"},
           number_cell(entry->training_objective),
           number_cell(test.objective),
           {interval ? fmt::format("[{}, {}]", round_for_table(interval->first),
                                   round_for_table(interval->second))
                     : std::string("-")},
           number_cell(entry->training_budget[budget].value),
           number_cell(test.budget[budget].value),
           {fmt::format("{}/{}", test.cases_held(budget), test.cases)},
           {std::to_string(entry->evaluations), static_cast<double>(entry->evaluations), false}});
    }
  }
  return table;
}

std::string budget_front_svg(const TunedFile& tuned, const std::string& id) {
  const auto points = budget_front_points(tuned, id);
  std::map<std::string, std::vector<FrontSample>> curves;
  std::vector<std::string> order;
  for (const TunedSection* point : points) {
    const double bound = point->front->at_most;
    for (const auto& entry : point->controllers) {
      if (curves.count(entry.type) == 0) order.push_back(entry.type);
      const TunedHeldOut& test = entry.tuned;
      FrontSample sample{bound, test.objective.value_or(std::numeric_limits<double>::quiet_NaN()),
                         0.0, 0.0, entry.feasible};
      sample.low = test.objective_interval ? test.objective_interval->first : sample.test;
      sample.high = test.objective_interval ? test.objective_interval->second : sample.test;
      curves[entry.type].push_back(sample);
    }
  }
  double x_low = std::numeric_limits<double>::infinity(), x_high = -x_low;
  double y_low = x_low, y_high = -x_low;
  for (const auto& [type, samples] : curves) {
    for (const auto& s : samples) {
      x_low = std::min(x_low, s.bound);
      x_high = std::max(x_high, s.bound);
      if (std::isnan(s.test)) continue;
      y_low = std::min(y_low, s.low);
      y_high = std::max(y_high, s.high);
    }
  }
  const std::string metric = points.empty() ? std::string() : points.front()->front->metric;
  std::string out = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0}\" height=\"{1}\" viewBox=\"0 0 {0} "
      "{1}\" font-family=\"sans-serif\" font-size=\"12\" role=\"img\" aria-label=\"{2}\">\n"
      "<text x=\"{3}\" y=\"20\" font-size=\"14\">{2}</text>\n",
      kFrontWidth, kFrontHeight,
      html_escape(fmt::format("front {}: held-out objective against the bound on {}", id, metric)),
      kFrontLeft);
  const double plot_w = kFrontWidth - kFrontLeft - kFrontRight,
               plot_h = kFrontHeight - kFrontTop - kFrontBottom;
  out += fmt::format(
      "<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"none\" stroke=\"#444\"/>\n",
      kFrontLeft, kFrontTop, plot_w, plot_h);
  if (curves.empty() || !std::isfinite(y_low)) {
    return out + fmt::format(
                     "<text x=\"{}\" y=\"{}\" text-anchor=\"middle\">no finished point</text>\n"
                     "</svg>\n",
                     kFrontLeft + plot_w / 2, kFrontTop + plot_h / 2);
  }
  const Axis x_axis = axis_over(x_low, x_high), y_axis = axis_over(y_low, y_high);
  const auto x_of = [&](double v) { return kFrontLeft + x_axis.fraction(v) * plot_w; };
  const auto y_of = [&](double v) { return kFrontTop + (1.0 - y_axis.fraction(v)) * plot_h; };
  // Ticks at the bounds themselves, and grid lines across the objective axis.
  for (const TunedSection* point : points) {
    const double bound = point->front->at_most;
    out += fmt::format(
        "<line x1=\"{0:.2f}\" y1=\"{1}\" x2=\"{0:.2f}\" y2=\"{2}\" stroke=\"#444\"/>"
        "<text x=\"{0:.2f}\" y=\"{3}\" text-anchor=\"middle\">{4:g}</text>\n",
        x_of(bound), kFrontTop + plot_h, kFrontTop + plot_h + 5, kFrontTop + plot_h + 18, bound);
  }
  for (const double tick : ticks_of(y_axis)) {
    out += fmt::format(
        "<line x1=\"{0}\" y1=\"{1:.2f}\" x2=\"{2}\" y2=\"{1:.2f}\" stroke=\"#ddd\"/>"
        "<text x=\"{3}\" y=\"{4:.2f}\" text-anchor=\"end\">{5:.4g}</text>\n",
        kFrontLeft, y_of(tick), kFrontLeft + plot_w, kFrontLeft - 6, y_of(tick) + 4, tick);
  }
  out += fmt::format(
      "<text x=\"{}\" y=\"{}\" text-anchor=\"middle\">bound on {}{}</text>\n"
      "<text x=\"16\" y=\"{}\" transform=\"rotate(-90 16 {})\" text-anchor=\"middle\">held-out "
      "{}{}</text>\n",
      kFrontLeft + plot_w / 2, kFrontHeight - 10, html_escape(metric), x_axis.log ? " (log)" : "",
      kFrontTop + plot_h / 2, kFrontTop + plot_h / 2, html_escape(objective_label(*points.front())),
      y_axis.log ? " (log)" : "");
  for (std::size_t c = 0; c < order.size(); ++c) {
    const std::string& type = order[c];
    const char* colour = kPalette[c % kPaletteSize];
    const std::string dash = c < kPaletteSize ? "" : " stroke-dasharray=\"6 3\"";
    std::string path;
    for (const auto& s : curves[type]) {
      if (std::isnan(s.test)) continue;
      path +=
          fmt::format("{}{:.2f},{:.2f}", path.empty() ? "M" : " L", x_of(s.bound), y_of(s.test));
    }
    out += fmt::format("<g><title>{}</title>\n", html_escape(type));
    if (!path.empty()) {
      out += fmt::format("<path d=\"{}\" fill=\"none\" stroke=\"{}\" stroke-width=\"2\"{}/>\n",
                         path, colour, dash);
    }
    for (const auto& s : curves[type]) {
      if (std::isnan(s.test)) continue;
      const double x = x_of(s.bound);
      out += fmt::format(
          "<line x1=\"{0:.2f}\" y1=\"{1:.2f}\" x2=\"{0:.2f}\" y2=\"{2:.2f}\" stroke=\"{3}\"/>"
          "<circle cx=\"{0:.2f}\" cy=\"{4:.2f}\" r=\"4\" stroke=\"{3}\" stroke-width=\"2\" "
          "fill=\"{5}\"><title>{6} at {7}: {8} [{9}, {10}]{11}</title></circle>\n",
          x, y_of(s.low), y_of(s.high), colour, y_of(s.test), s.feasible ? colour : "white",
          html_escape(type), round_for_table(s.bound), round_for_table(s.test),
          round_for_table(s.low), round_for_table(s.high),
          s.feasible ? "" : " (no feasible gains: the least violating)");
    }
    const double legend_y = kFrontTop + 14.0 + 18.0 * static_cast<double>(c);
    out += fmt::format(
        "<line x1=\"{0}\" y1=\"{1:.1f}\" x2=\"{2}\" y2=\"{1:.1f}\" stroke=\"{3}\" "
        "stroke-width=\"2\"{4}/><text x=\"{5}\" y=\"{6:.1f}\">{7}</text>\n</g>\n",
        kFrontWidth - kFrontRight + 12, legend_y, kFrontWidth - kFrontRight + 36, colour, dash,
        kFrontWidth - kFrontRight + 42, legend_y + 4, html_escape(type));
  }
  return out + "</svg>\n";
}

}  // namespace ctrlbench
