#include "reports/figures/price_of_bound_figure.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <vector>

#include <fmt/format.h>

namespace ctrlbench {
namespace {

using Json = nlohmann::json;

/// What the runs of one controller at one declared bound measured.
struct AtBound {
  std::vector<double> settling;  ///< settling times of the runs that settled [s]
  std::vector<double> peaks;     ///< peak torques of the runs that finished [N m]
  std::size_t unsettled = 0;     ///< failed, or not settled within the horizon
};

/// The declared bound in seconds of a run's controller, when it declares one.
std::optional<double> declared_seconds(const Json& run) {
  const Json& controller = run.value("controller", Json());
  const Json& bound = controller.is_object() ? controller.value("declared_bound", Json()) : Json();
  const Json& seconds = bound.is_object() ? bound.value("seconds", Json()) : Json();
  if (!seconds.is_number()) return std::nullopt;
  return seconds.get<double>();
}

}  // namespace

std::optional<PriceOfBoundFigure> price_of_bound_figure(const Json& report) {
  // The controllers in order of their first run, and what each measured per declared bound.
  std::vector<std::string> controllers;
  std::map<std::string, std::map<double, AtBound>> measured;
  for (const auto& run : report.at("runs")) {
    const auto bound = declared_seconds(run);
    if (!bound) continue;
    const std::string controller = run.at("controller").value("type", "");
    if (measured.find(controller) == measured.end()) controllers.push_back(controller);
    AtBound& at = measured[controller][*bound];
    const Json& metrics = run.value("metrics", Json());
    if (run.value("status", "") != "ok" || !metrics.is_object()) {
      ++at.unsettled;
      continue;
    }
    const Json& settling = metrics.value("settling_time", Json::array());
    const Json& time = settling.empty() ? Json() : settling.front().value("max", Json());
    if (time.is_number()) {
      at.settling.push_back(time.get<double>());
    } else {
      ++at.unsettled;
    }
    const Json& peak = metrics.value("peak_torque", Json());
    if (peak.is_object() && peak.value("max", Json()).is_number()) {
      at.peaks.push_back(peak.at("max").get<double>());
    }
  }
  std::erase_if(controllers, [&](const std::string& name) { return measured.at(name).size() < 2; });
  if (controllers.empty()) return std::nullopt;

  // One x per declared bound of any swept controller (uPlot's aligned data); a controller has
  // no value at another's bounds.
  std::set<double> all_bounds;
  for (const auto& name : controllers) {
    for (const auto& [bound, at] : measured.at(name)) all_bounds.insert(bound);
  }
  const std::vector<double> x(all_bounds.begin(), all_bounds.end());
  const auto index_of = [&](double bound) {
    return static_cast<std::size_t>(std::lower_bound(x.begin(), x.end(), bound) - x.begin());
  };
  constexpr double kNone = std::numeric_limits<double>::quiet_NaN();

  PriceOfBoundFigure figure;
  Chart& settling = figure.settling;
  settling.title = "worst settling time against the declared bound";
  settling.x_label = "declared bound T [s]";
  settling.y_label = "worst settling time / T";
  settling.markers = true;
  settling.y_from_zero = true;
  settling.x = x;
  settling.guides.push_back({ChartGuide::Axis::kY, 1.0, "measured = declared"});
  Chart& torque = figure.torque;
  torque.title = "largest peak torque against the declared bound";
  torque.x_label = "declared bound T [s]";
  torque.y_label = "largest peak |u| [N m]";
  torque.markers = true;
  // Peaks span decades between a loose and a tight bound: |u| on a log scale, on the page too.
  torque.log_y = true;
  torque.offers_log = true;
  torque.x = x;

  std::vector<std::string> unsettled_counts;
  for (const auto& name : controllers) {
    ChartSeries worst{name, name, std::vector<double>(x.size(), kNone)};
    ChartSeries largest{name, name, std::vector<double>(x.size(), kNone)};
    std::size_t unsettled = 0;
    for (const auto& [bound, at] : measured.at(name)) {
      const std::size_t i = index_of(bound);
      unsettled += at.unsettled;
      if (!at.settling.empty()) {
        worst.values[i] = *std::max_element(at.settling.begin(), at.settling.end()) / bound;
      }
      if (!at.peaks.empty()) {
        largest.values[i] = *std::max_element(at.peaks.begin(), at.peaks.end());
      }
    }
    if (unsettled > 0) unsettled_counts.push_back(fmt::format("{} {}", name, unsettled));
    settling.series.push_back(std::move(worst));
    torque.series.push_back(std::move(largest));
  }
  const std::string names = fmt::format("{}", fmt::join(controllers, ", "));
  settling.alt = fmt::format(
      "The worst settling time over each controller's runs at a declared bound, divided by that "
      "bound, against the bound, one series of markers per controller ({}); dashed: a ratio of "
      "1, where the bound is met exactly",
      names);
  torque.alt = fmt::format(
      "The largest peak torque of each controller's runs at a declared bound, against the bound, "
      "on a log scale ({})",
      names);
  figure.caption = fmt::format(
      "Controllers run at several declared bounds: the worst settling time (first band) at each "
      "bound, as a fraction of it (a marker above 1 is a violation), and the largest peak "
      "torque the runs needed. Runs that failed or did not settle have no marker: {}.",
      unsettled_counts.empty() ? std::string("none")
                               : fmt::format("{}", fmt::join(unsettled_counts, ", ")));
  return figure;
}

}  // namespace ctrlbench
