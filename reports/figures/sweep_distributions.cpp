#include "reports/figures/sweep_distributions.hpp"

#include <algorithm>
#include <limits>

#include <fmt/format.h>

namespace ctrlbench {
namespace {

using Json = nlohmann::json;

/// The most points a distribution chart's x has: beyond it, every k-th of the sorted values.
constexpr std::size_t kDistributionPoints = 800;

struct GroupValues {
  std::string label;
  std::string controller;
  std::vector<double> values;  ///< sorted
  std::size_t finished = 0;
  std::string note;
};

std::vector<GroupValues> values_of(const Json& grouping, const RunsById& runs,
                                   const MetricColumn& column) {
  std::vector<GroupValues> out;
  for (const auto& group : grouping.at("groups")) {
    GroupValues g;
    g.label = group.at("label").get<std::string>();
    g.controller = group.at("key").value("controller.type", std::string());
    std::size_t unsettled = 0;
    for (const auto& id : group.at("run_ids")) {
      const auto found = runs.find(id.get<std::string>());
      if (found == runs.end() || found->second->at("status") != "ok") continue;
      ++g.finished;
      const MetricValue v = column.read(found->second->at("metrics"));
      if (v.kind == MetricValue::Kind::kValue) g.values.push_back(v.value);
      if (v.kind == MetricValue::Kind::kUnsettled) ++unsettled;
    }
    std::sort(g.values.begin(), g.values.end());
    std::vector<std::string> notes;
    if (unsettled > 0) notes.push_back(fmt::format("{} unsettled", unsettled));
    const std::size_t failed = group.at("runs").get<std::size_t>() - g.finished;
    if (failed > 0) notes.push_back(fmt::format("{} diverged or failed", failed));
    for (const auto& n : notes) {
      if (!g.note.empty()) g.note += ", ";
      g.note += n;
    }
    out.push_back(std::move(g));
  }
  return out;
}

Chart distribution_chart(const std::vector<GroupValues>& groups, const MetricColumn& column,
                         const std::string& axis) {
  std::vector<double> grid;
  for (const auto& g : groups) grid.insert(grid.end(), g.values.begin(), g.values.end());
  std::sort(grid.begin(), grid.end());
  grid.erase(std::unique(grid.begin(), grid.end()), grid.end());
  if (grid.size() > kDistributionPoints) {
    std::vector<double> every;
    for (std::size_t k = 0; k < kDistributionPoints; ++k) {
      every.push_back(grid[k * (grid.size() - 1) / (kDistributionPoints - 1)]);
    }
    grid = std::move(every);
  }
  Chart chart;
  chart.title = "distribution of " + column.label;
  chart.x_label = axis;
  chart.y_label = "fraction of runs";
  chart.step = true;
  chart.x = grid;
  for (const auto& g : groups) {
    ChartSeries series{g.label, g.controller, {}};
    for (const double x : grid) {
      const auto at_most = std::upper_bound(g.values.begin(), g.values.end(), x) - g.values.begin();
      series.values.push_back(g.finished == 0
                                  ? std::numeric_limits<double>::quiet_NaN()
                                  : static_cast<double>(at_most) / static_cast<double>(g.finished));
    }
    chart.series.push_back(std::move(series));
  }
  chart.alt = fmt::format(
      "Empirical distribution function of {} per group: the fraction of the runs that finished "
      "whose value is at most x",
      axis);
  return chart;
}

}  // namespace

RunsById runs_by_id(const Json& report) {
  RunsById out;
  for (const auto& run : report.at("runs")) out.emplace(run.at("id").get<std::string>(), &run);
  return out;
}

MetricDistribution metric_distribution(const Json& grouping, const RunsById& runs,
                                       const MetricColumn& column) {
  const std::vector<GroupValues> groups = values_of(grouping, runs, column);
  MetricDistribution out;
  out.axis = column.unit.empty() ? column.label : fmt::format("{} [{}]", column.label, column.unit);
  for (const auto& g : groups) out.boxes.push_back({g.label, g.values, g.note});
  out.distribution = distribution_chart(groups, column, out.axis);
  return out;
}

std::string distribution_box_plot_svg(const MetricDistribution& distribution,
                                      const MetricColumn& column) {
  return box_plot_svg(
      "box plot of " + column.label, distribution.axis, distribution.boxes,
      fmt::format("Box plots of {} for {} groups", distribution.axis, distribution.boxes.size()));
}

}  // namespace ctrlbench
