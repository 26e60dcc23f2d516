// A chart of the web page, declared once and drawn twice: as the data of an interactive uPlot
// chart (reports/web/page.js: zoom, pan, values under the cursor, series toggled) and as a static
// SVG figure that shows when JavaScript is off. Series share one x array (uPlot's aligned data);
// a NaN value is a gap. Colours are the Okabe-Ito palette, distinct for the common forms of
// colour blindness; from the ninth series on they repeat dashed.
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

namespace ctrlbench {

/// Okabe and Ito's eight colours, black last but one, yellow (weak on white) last.
inline constexpr std::array<std::string_view, 8> kSeriesColors{
    "#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00", "#56B4E9", "#000000", "#F0E442"};

struct ChartSeries {
  std::string label;
  std::string controller;      ///< for the page's controller filter; "" when none
  std::vector<double> values;  ///< one per x; NaN: no value
};

/// A line drawn across the plot: a settling band (y, drawn at +-value when symmetric) or a
/// declared bound (x).
struct ChartGuide {
  enum class Axis { kX, kY };
  Axis axis = Axis::kY;
  double value = 0.0;
  std::string label;
  bool symmetric = false;
};

struct Chart {
  std::string title;
  std::string x_label;
  std::string y_label;
  std::string alt;          ///< what the chart shows, in words (alt text of both forms)
  bool offers_log = false;  ///< the page offers log10 |y| (a tracking error)
  bool step = false;        ///< drawn as steps (an empirical distribution function)
  bool markers = false;     ///< drawn as a marker per value, no line (a scatter of runs)
  bool log_x = false;       ///< x on a log10 scale (every x > 0)
  /// |y| on a log10 scale, as the page's log view draws it (a value of 0 is not drawn); the
  /// static figure only: the page offers it by offers_log
  bool log_y = false;
  bool y_from_zero = false;  ///< the y axis starts at 0 (a duration)
  std::vector<double> x;     ///< increasing
  std::vector<ChartSeries> series;
  std::vector<ChartGuide> guides;
};

/// A tick's value in the fewest digits: "0.5", "1", "2e-05".
std::string axis_tick_text(double value);

/// The colour and dash of series `index`: kSeriesColors in turn, dashed from the ninth on.
std::string_view series_color(std::size_t index);
bool series_dashed(std::size_t index);

/// The chart's data for page.js: numbers to 5 significant digits (x) and 4 (values), null for
/// NaN; safe inside a <script> element (every '<' written as the JSON escape \u003c).
std::string chart_data_json(const Chart& chart);

/// The static figure: axes with round ticks, each series a polyline reduced to at most two
/// points (its minimum and maximum) per two pixels of width, the guides dashed, a legend.
/// role="img" with the alt text as its title.
std::string chart_svg(const Chart& chart);

/// The <figure> of a chart: the data, the static SVG, the caption. data-group (when not empty)
/// lets the page's group filter hide it.
std::string chart_figure(const Chart& chart, const std::string& caption,
                         const std::string& group = "");

}  // namespace ctrlbench
