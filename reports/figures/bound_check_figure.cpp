#include "reports/figures/bound_check_figure.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>

#include <fmt/format.h>

namespace ctrlbench {
namespace {

using Json = nlohmann::json;

struct Point {
  double initial_error;
  std::size_t controller;
  double settling_time;  ///< NaN: unsettled; undecided: the horizon
  bool undecided;        ///< not settled when a horizon shorter than the bound ended
};

}  // namespace

std::optional<BoundCheckFigure> bound_check_figure(const Json& report) {
  // A controller run at several declared bounds has no one line to be measured against: then
  // every run is drawn as its settling time over its own bound, against one line at 1.
  std::map<std::string, std::set<double>> declared;
  for (const auto& run : report.at("runs")) {
    const Json& metrics = run.at("metrics");
    const Json& check = metrics.is_object() ? metrics.value("bound_check", Json()) : Json();
    if (check.is_object() && check.value("declared_bound", Json()).is_number()) {
      declared[run.at("controller").value("type", "")].insert(
          check.at("declared_bound").get<double>());
    }
  }
  const bool relative = std::any_of(declared.begin(), declared.end(),
                                    [](const auto& entry) { return entry.second.size() > 1; });
  std::vector<std::string> controllers;
  std::vector<Point> points;
  std::map<std::string, double> bounds;  // declared bound per controller, when it has one
  std::size_t unsettled = 0;
  std::size_t undecided = 0;
  for (const auto& run : report.at("runs")) {
    const Json& metrics = run.at("metrics");
    if (!metrics.is_object() || !metrics.contains("bound_check") ||
        !metrics.contains("initial_error")) {
      continue;
    }
    const Json& check = metrics.at("bound_check");
    const Json& norm = metrics.at("initial_error").value("norm", Json());
    if (!check.is_object() || !norm.is_number()) continue;
    const std::string controller = run.at("controller").value("type", "");
    // Relative to its own bound: a run without one has no place on the figure.
    double scale = 1.0;
    if (relative) {
      if (!check.value("declared_bound", Json()).is_number()) continue;
      scale = check.at("declared_bound").get<double>();
    }
    const auto at = std::find(controllers.begin(), controllers.end(), controller);
    const auto index = static_cast<std::size_t>(at - controllers.begin());
    if (at == controllers.end()) controllers.push_back(controller);
    if (check.value("declared_bound", Json()).is_number()) {
      bounds[controller] = check.at("declared_bound").get<double>();
    }
    const Json& time = check.value("settling_time", Json());
    const Json& horizon = run.value("horizon", Json());
    if (check.value("verdict", Json()) == "undecided" && horizon.is_number()) {
      // Drawn at its horizon in a series of its own: it had not settled by then, and may
      // still settle within its bound.
      ++undecided;
      points.push_back({norm.get<double>(), index, horizon.get<double>() / scale, true});
      continue;
    }
    if (!time.is_number()) ++unsettled;
    points.push_back(
        {norm.get<double>(), index,
         time.is_number() ? time.get<double>() / scale : std::numeric_limits<double>::quiet_NaN(),
         false});
  }
  if (points.empty() || bounds.empty()) return std::nullopt;
  // One x per run, in increasing order (uPlot's aligned data): each run's value sits in its
  // controller's series, the others have none there.
  std::stable_sort(points.begin(), points.end(), [](const Point& a, const Point& b) {
    return a.initial_error < b.initial_error;
  });
  BoundCheckFigure figure;
  Chart& chart = figure.chart;
  chart.title = relative ? "settling time over its declared bound against the initial error"
                         : "settling time against the initial error";
  chart.x_label = "||e(0)|| [rad]";
  chart.y_label = relative ? "settling time / declared bound" : "settling time [s]";
  chart.markers = true;
  chart.y_from_zero = true;
  const double smallest = points.front().initial_error;
  const double largest = points.back().initial_error;
  chart.log_x = smallest > 0.0 && largest >= 10.0 * smallest;
  for (const auto& name : controllers) {
    chart.series.push_back({name, name, std::vector<double>(points.size(), NAN)});
  }
  const std::size_t undecided_series = chart.series.size();
  if (undecided > 0) {
    chart.series.push_back(
        {"undecided (horizon before its bound)", "", std::vector<double>(points.size(), NAN)});
  }
  for (std::size_t i = 0; i < points.size(); ++i) {
    chart.x.push_back(points[i].initial_error);
    chart.series[points[i].undecided ? undecided_series : points[i].controller].values[i] =
        points[i].settling_time;
  }
  // One line per declared bound, naming the controllers that declare it.
  std::map<double, std::string> lines;
  for (const auto& name : controllers) {
    const auto found = bounds.find(name);
    if (found == bounds.end()) continue;
    std::string& label = lines[found->second];
    if (!label.empty()) label += ", ";
    label += name;
  }
  if (relative) {
    chart.guides.push_back({ChartGuide::Axis::kY, 1.0, "measured = declared bound"});
  } else {
    for (const auto& [bound, names] : lines) {
      chart.guides.push_back({ChartGuide::Axis::kY, bound,
                              fmt::format("{}: bound {} s", names, axis_tick_text(bound))});
    }
  }
  chart.alt = fmt::format(
      "Settling time in the first band of {} runs{} against the norm of their initial error, one "
      "series of markers per controller ({}); dashed: {}",
      points.size() - unsettled - undecided, relative ? ", over each run's declared bound," : "",
      fmt::join(controllers, ", "), relative ? "a ratio of 1" : "each declared bound");
  figure.caption = fmt::format(
      "Each run's settling time (first band){} against ||e(0)||{}; a marker above {} is a "
      "violation. {} run{} did not settle and {} no marker.",
      relative ? " over its own declared bound (a controller runs at several)" : "",
      chart.log_x ? " (log scale)" : "",
      relative ? "the dashed line at 1" : "its controller's dashed line", unsettled,
      unsettled == 1 ? "" : "s", unsettled == 1 ? "has" : "have");
  if (undecided > 0) {
    figure.caption += fmt::format(
        " {} run{} had not settled when {} horizon ended, before the declared bound: undecided, "
        "neither respected nor a violation, drawn at {} horizon.",
        undecided, undecided == 1 ? "" : "s", undecided == 1 ? "its" : "their",
        undecided == 1 ? "its" : "their");
  }
  return figure;
}

}  // namespace ctrlbench
