#include "reports/figures/chart.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "reports/axis_ticks.hpp"
#include "reports/table_formats.hpp"

namespace ctrlbench {
namespace {

// The static figure's frame, in SVG user units (CSS pixels at 100 %).
constexpr double kChartWidth = 640.0;
constexpr double kChartPlotHeight = 230.0;
constexpr double kChartLeft = 68.0;
constexpr double kChartRight = 14.0;
constexpr double kChartTop = 30.0;
constexpr double kChartAxisBelow = 42.0;
constexpr double kChartLegendRow = 16.0;
/// The static figure keeps at most two points per this many pixels of width.
constexpr double kStaticColumnWidth = 2.0;

struct ValueSpan {
  double low = std::numeric_limits<double>::infinity();
  double high = -std::numeric_limits<double>::infinity();
  void include(double v) {
    if (!std::isfinite(v)) return;
    low = std::min(low, v);
    high = std::max(high, v);
  }
  bool empty() const { return !(low <= high); }
};

/// `r` padded by 5 % of its span each side; `if_empty` when it holds no value, and a flat
/// range (span at most `flat`) first widened by 1 each side.
ValueSpan padded(ValueSpan r, ValueSpan if_empty, double flat) {
  if (r.empty()) r = if_empty;
  if (r.high - r.low <= flat) {
    r.low -= 1.0;
    r.high += 1.0;
  }
  const double pad = 0.05 * (r.high - r.low);
  r.low -= pad;
  r.high += pad;
  return r;
}

/// The range padded (a flat series gets +-1), and its ticks at round values.
std::pair<ValueSpan, std::vector<double>> axis_of(ValueSpan values) {
  const ValueSpan r = padded(values, {0.0, 1.0}, 1e-300);
  const double step = round_step(r.high - r.low, 5);
  std::vector<double> ticks;
  for (double t = std::ceil(r.low / step) * step; t <= r.high + 1e-9 * step; t += step) {
    ticks.push_back(std::abs(t) < 1e-9 * step ? 0.0 : t);
  }
  return {r, ticks};
}

/// A log axis over log10 values: the range padded (a flat series gets a decade each side),
/// ticked at 1, 2 and 5 times the powers of ten (reports/axis_ticks.hpp). The ticks are values,
/// not their logarithms, as a linear axis's.
std::pair<ValueSpan, std::vector<double>> log_axis_of(ValueSpan log_values) {
  const ValueSpan r = padded(log_values, {-1.0, 0.0}, 1e-12);
  return {r, decade_ticks(std::pow(10.0, r.low), std::pow(10.0, r.high))};
}

std::string number(double v, int digits) {
  return std::isfinite(v) ? fmt::format("{:.{}g}", v, digits) : std::string("null");
}

std::string json_string(const std::string& text) { return nlohmann::json(text).dump(); }

/// The points of one series in pixels, at most two per pixel column (its lowest and highest,
/// in the order they come), so that peaks survive and the file stays small.
std::string polyline_points(const std::vector<double>& x, const std::vector<double>& values,
                            const auto& to_px, const auto& to_py) {
  std::string out;
  constexpr long kNone = std::numeric_limits<long>::min();
  long column = kNone;
  double px = 0.0, low = 0.0, high = 0.0;
  std::size_t low_at = 0, high_at = 0;
  const auto flush = [&] {
    if (column == kNone) return;
    const bool low_first = low_at <= high_at;
    out += fmt::format("{:.0f},{:.1f} ", px, low_first ? low : high);
    if (low_at != high_at) out += fmt::format("{:.0f},{:.1f} ", px, low_first ? high : low);
  };
  for (std::size_t i = 0; i < x.size() && i < values.size(); ++i) {
    if (!std::isfinite(values[i])) continue;
    const double yp = to_py(values[i]);
    if (!std::isfinite(yp)) continue;  // 0 on a log axis
    const long c = std::lround(to_px(x[i]) / kStaticColumnWidth);
    if (c != column) {
      flush();
      column = c;
      px = static_cast<double>(c) * kStaticColumnWidth;
      low = high = yp;
      low_at = high_at = i;
      continue;
    }
    if (yp < low) {
      low = yp;
      low_at = i;
    }
    if (yp > high) {
      high = yp;
      high_at = i;
    }
  }
  flush();
  return out;
}

}  // namespace

std::string axis_tick_text(double value) { return fmt::format("{:.6g}", value); }

std::string_view series_color(std::size_t index) {
  return kSeriesColors[index % kSeriesColors.size()];
}

bool series_dashed(std::size_t index) { return index >= kSeriesColors.size(); }

std::string chart_data_json(const Chart& chart) {
  std::string out = fmt::format(
      "{{\"title\":{},\"x_label\":{},\"y_label\":{},\"log\":{},\"step\":{},"
      "\"markers\":{},\"log_x\":{},\"y_zero\":{},\"x\":[",
      json_string(chart.title), json_string(chart.x_label), json_string(chart.y_label),
      chart.offers_log, chart.step, chart.markers, chart.log_x, chart.y_from_zero);
  for (std::size_t i = 0; i < chart.x.size(); ++i) {
    if (i > 0) out += ',';
    out += number(chart.x[i], 5);
  }
  out += "],\"series\":[";
  for (std::size_t s = 0; s < chart.series.size(); ++s) {
    const ChartSeries& series = chart.series[s];
    out +=
        fmt::format("{}{{\"label\":{},\"color\":\"{}\",\"dash\":{}", s == 0 ? "" : ",",
                    json_string(series.label), series_color(s), series_dashed(s) ? "[6,3]" : "[]");
    if (!series.controller.empty()) out += ",\"controller\":" + json_string(series.controller);
    out += ",\"values\":[";
    for (std::size_t i = 0; i < series.values.size(); ++i) {
      if (i > 0) out += ',';
      out += number(series.values[i], 4);
    }
    out += "]}";
  }
  out += "],\"guides\":[";
  for (std::size_t g = 0; g < chart.guides.size(); ++g) {
    const ChartGuide& guide = chart.guides[g];
    out += fmt::format("{}{{\"axis\":\"{}\",\"value\":{},\"label\":{},\"symmetric\":{}}}",
                       g == 0 ? "" : ",", guide.axis == ChartGuide::Axis::kX ? "x" : "y",
                       number(guide.value, 6), json_string(guide.label), guide.symmetric);
  }
  out += "]}";
  // Inside <script>, "</script" would close the element and "<!--" change how it is read: '<'
  // is written as the JSON escape \u003c (it only occurs inside strings), so a label is data.
  std::string safe;
  safe.reserve(out.size());
  for (const char c : out) {
    if (c == '<') {
      safe += "\\u003c";
    } else {
      safe += c;
    }
  }
  return safe;
}

std::string chart_svg(const Chart& chart) {
  // A log y axis maps log10 |y| linearly; y = 0 has no place on it.
  const auto y_of = [&](double v) {
    if (!chart.log_y) return v;
    return v != 0.0 ? std::log10(std::abs(v)) : std::numeric_limits<double>::quiet_NaN();
  };
  ValueSpan xr, yr;
  for (const double v : chart.x) xr.include(v);
  for (const auto& series : chart.series) {
    for (const double v : series.values) yr.include(y_of(v));
  }
  for (const auto& guide : chart.guides) {
    if (guide.axis == ChartGuide::Axis::kY) {
      yr.include(y_of(guide.value));
      if (guide.symmetric && !chart.log_y) yr.include(-guide.value);
    }
  }
  if (chart.y_from_zero && !chart.log_y) yr.include(0.0);
  if (xr.empty()) xr = {0.0, 1.0};
  if (xr.high <= xr.low) xr.high = xr.low + 1.0;
  // Markers keep clear of the frame: 4 % of the span each side (of log10 x on a log axis).
  if (chart.markers) {
    if (chart.log_x && xr.low > 0.0) {
      const double pad = std::pow(xr.high / xr.low, 0.04);
      xr = {xr.low / pad, xr.high * pad};
    } else {
      const double pad = 0.04 * (xr.high - xr.low);
      xr = {xr.low - pad, xr.high + pad};
    }
  }
  // Not a structured binding: clang 14 cannot capture one in the lambdas below.
  const auto y_axis = chart.log_y ? log_axis_of(yr) : axis_of(yr);
  const ValueSpan& y_range = y_axis.first;
  const std::vector<double>& y_ticks = y_axis.second;
  // A log axis maps log10 x linearly, ticked as every figure's (reports/axis_ticks.hpp); x <= 0
  // cannot be drawn on it.
  const bool log_x = chart.log_x && xr.low > 0.0;
  const auto x_of = [&](double v) { return log_x ? std::log10(v) : v; };
  std::vector<double> x_ticks;
  if (log_x) {
    x_ticks = decade_ticks(xr.low, xr.high);
  } else {
    const double x_step = round_step(xr.high - xr.low, 6);
    for (double t = std::ceil(xr.low / x_step) * x_step; t <= xr.high + 1e-9 * x_step;
         t += x_step) {
      x_ticks.push_back(std::abs(t) < 1e-9 * x_step ? 0.0 : t);
    }
  }

  // The legend, under the axis, wrapped into rows.
  std::vector<std::pair<double, double>> legend_at;
  double lx = kChartLeft, ly = kChartTop + kChartPlotHeight + kChartAxisBelow;
  for (const auto& series : chart.series) {
    const double w = 28.0 + 6.2 * static_cast<double>(series.label.size());
    if (lx + w > kChartWidth - kChartRight && lx > kChartLeft) {
      lx = kChartLeft;
      ly += kChartLegendRow;
    }
    legend_at.emplace_back(lx, ly);
    lx += w + 10.0;
  }
  const double height = ly + (chart.series.empty() ? 0.0 : kChartLegendRow);
  const double plot_w = kChartWidth - kChartLeft - kChartRight;
  const auto to_px = [&](double v) {
    return kChartLeft + (x_of(v) - x_of(xr.low)) / (x_of(xr.high) - x_of(xr.low)) * plot_w;
  };
  const auto to_py = [&](double v) {
    return kChartTop + (y_range.high - y_of(v)) / (y_range.high - y_range.low) * kChartPlotHeight;
  };

  std::string out = fmt::format(
      "<svg class=\"static-chart\" xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 {0:.0f} "
      "{1:.0f}\" width=\"{0:.0f}\" height=\"{1:.0f}\" role=\"img\" aria-label=\"{2}\" "
      "font-family=\"sans-serif\" font-size=\"11\"><title>{2}</title>\n"
      "<text x=\"{3:.1f}\" y=\"18\" font-size=\"13\" font-weight=\"bold\" "
      "text-anchor=\"middle\">{4}</text>\n",
      kChartWidth, height, html_escape(chart.alt), kChartLeft + plot_w / 2,
      html_escape(chart.title));
  out += fmt::format(
      "<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.1f}\" fill=\"none\" "
      "stroke=\"#888\"/>\n",
      kChartLeft, kChartTop, plot_w, kChartPlotHeight);
  for (const double t : y_ticks) {
    const double y = to_py(t);
    out += fmt::format(
        "<line x1=\"{0:.1f}\" x2=\"{1:.1f}\" y1=\"{2:.1f}\" y2=\"{2:.1f}\" stroke=\"#e4e4e4\"/>"
        "<text x=\"{3:.1f}\" y=\"{4:.1f}\" text-anchor=\"end\">{5}</text>\n",
        kChartLeft, kChartLeft + plot_w, y, kChartLeft - 4, y + 4, axis_tick_text(t));
  }
  for (const double t : x_ticks) {
    const double x = to_px(t);
    out += fmt::format(
        "<line x1=\"{0:.1f}\" x2=\"{0:.1f}\" y1=\"{1:.1f}\" y2=\"{2:.1f}\" stroke=\"#e4e4e4\"/>"
        "<text x=\"{0:.1f}\" y=\"{3:.1f}\" text-anchor=\"middle\">{4}</text>\n",
        x, kChartTop, kChartTop + kChartPlotHeight, kChartTop + kChartPlotHeight + 14,
        axis_tick_text(t));
  }
  out += fmt::format(
      "<text x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"middle\">{}</text>\n"
      "<text transform=\"translate(14 {:.1f}) rotate(-90)\" text-anchor=\"middle\">{}</text>\n",
      kChartLeft + plot_w / 2, kChartTop + kChartPlotHeight + 30, html_escape(chart.x_label),
      kChartTop + kChartPlotHeight / 2, html_escape(chart.y_label));
  std::vector<double> labelled;  // the heights of the y guides' labels, so that none overlaps
  for (const auto& guide : chart.guides) {
    std::vector<double> at{guide.value};
    if (guide.axis == ChartGuide::Axis::kY && guide.symmetric && !chart.log_y) {
      at.push_back(-guide.value);
    }
    for (const double v : at) {
      if (guide.axis == ChartGuide::Axis::kX) {
        if (v < xr.low || v > xr.high) continue;
        out += fmt::format(
            "<line x1=\"{0:.1f}\" x2=\"{0:.1f}\" y1=\"{1:.1f}\" y2=\"{2:.1f}\" stroke=\"#555\" "
            "stroke-dasharray=\"6 4\"/><text x=\"{3:.1f}\" y=\"{4:.1f}\">{5}</text>\n",
            to_px(v), kChartTop, kChartTop + kChartPlotHeight, to_px(v) + 4, kChartTop + 12,
            html_escape(guide.label));
        continue;
      }
      const double y = to_py(v);
      out += fmt::format(
          "<line x1=\"{0:.1f}\" x2=\"{1:.1f}\" y1=\"{2:.1f}\" y2=\"{2:.1f}\" stroke=\"#555\" "
          "stroke-dasharray=\"6 4\"/>\n",
          kChartLeft, kChartLeft + plot_w, y);
      const bool free = std::all_of(labelled.begin(), labelled.end(),
                                    [&](double other) { return std::abs(other - y) > 12; });
      if (v > 0 && free) {
        out += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"end\">{}</text>\n",
                           kChartLeft + plot_w - 4, y - 3, html_escape(guide.label));
        labelled.push_back(y);
      }
    }
  }
  for (std::size_t s = 0; s < chart.series.size(); ++s) {
    const ChartSeries& series = chart.series[s];
    const std::string dash = series_dashed(s) ? " stroke-dasharray=\"6 3\"" : "";
    if (chart.markers) {
      for (std::size_t i = 0; i < chart.x.size() && i < series.values.size(); ++i) {
        if (!std::isfinite(y_of(series.values[i])) || (log_x && chart.x[i] <= 0.0)) continue;
        out += fmt::format("<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"2.5\" fill=\"{}\"/>",
                           to_px(chart.x[i]), to_py(series.values[i]), series_color(s));
      }
      out += "\n";
    } else if (chart.step) {
      // A step function: each value holds until the next x.
      std::vector<double> xs, vs;
      for (std::size_t i = 0; i < chart.x.size() && i < series.values.size(); ++i) {
        if (i > 0) {
          xs.push_back(chart.x[i]);
          vs.push_back(series.values[i - 1]);
        }
        xs.push_back(chart.x[i]);
        vs.push_back(series.values[i]);
      }
      out += fmt::format(
          "<polyline fill=\"none\" stroke=\"{}\" stroke-width=\"1.5\"{} points=\"{}\"/>\n",
          series_color(s), dash, polyline_points(xs, vs, to_px, to_py));
    } else {
      out += fmt::format(
          "<polyline fill=\"none\" stroke=\"{}\" stroke-width=\"1.2\"{} points=\"{}\"/>\n",
          series_color(s), dash, polyline_points(chart.x, series.values, to_px, to_py));
    }
    const auto [x, y] = legend_at[s];
    out += fmt::format(
        "<line x1=\"{0:.1f}\" x2=\"{1:.1f}\" y1=\"{2:.1f}\" y2=\"{2:.1f}\" stroke=\"{3}\" "
        "stroke-width=\"2\"{4}/><text x=\"{5:.1f}\" y=\"{6:.1f}\">{7}</text>\n",
        x, x + 20, y - 4, series_color(s), dash, x + 24, y, html_escape(series.label));
  }
  return out + "</svg>";
}

std::string chart_figure(const Chart& chart, const std::string& caption, const std::string& group) {
  return fmt::format(
      "<figure class=\"chart\" data-alt=\"{0}\"{1}><script type=\"application/json\" "
      "class=\"chart-data\">{2}</script>\n<div class=\"static-figure\">{3}</div>\n"
      "<figcaption>{4}</figcaption></figure>\n",
      html_escape(chart.alt),
      group.empty() ? std::string() : fmt::format(" data-group=\"{}\"", html_escape(group)),
      chart_data_json(chart), chart_svg(chart), html_escape(caption));
}

}  // namespace ctrlbench
