#include "reports/figures/report_figures.hpp"

#include <set>

#include <fmt/format.h>

#include "reports/figures/bound_check_figure.hpp"
#include "reports/figures/chart.hpp"
#include "reports/figures/figure_sheet.hpp"
#include "reports/figures/price_of_bound_figure.hpp"
#include "reports/figures/run_charts.hpp"
#include "reports/figures/sweep_distributions.hpp"
#include "reports/figures/sweep_figure_columns.hpp"

namespace ctrlbench {
namespace {

using Json = nlohmann::json;

/// Min/max buckets per time series: the static chart keeps two points per two pixels of its
/// 640, so more buckets than this add bytes and no detail.
constexpr std::size_t kPlotBuckets = 700;

/// One figure file per quantity of a group's time series: its CSV prefix, the file's suffix,
/// what its title calls it, and whether |y| on a log scale is drawn beside.
struct TimeSeriesFile {
  const char* prefix;
  const char* suffix;
  const char* what;
  bool log_beside;
};

constexpr TimeSeriesFile kTimeSeriesFiles[] = {{"e", "tracking", "tracking error", true},
                                               {"z", "virtual", "virtual error", true},
                                               {"s", "sliding", "sliding variable", true},
                                               {"u", "torque", "applied torque", false}};

/// A name safe in a file name on every system: letters, digits, '.', '_' and '-'.
std::string file_safe(const std::string& name) {
  std::string out;
  for (const char c : name) {
    const bool safe = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                      c == '.' || c == '_' || c == '-';
    out += safe ? c : '_';
  }
  return out;
}

void time_series_figures(const Json& report, const std::filesystem::path& directory,
                         ReportFigures& out) {
  std::vector<std::string> prefixes;
  for (const auto& file : kTimeSeriesFiles) prefixes.emplace_back(file.prefix);
  for (const RunGroup& group : group_runs(report)) {
    GroupCharts charts = group_charts(group, directory, kPlotBuckets, prefixes);
    out.problems.insert(out.problems.end(), charts.problems.begin(), charts.problems.end());
    for (const auto& file : kTimeSeriesFiles) {
      std::vector<std::string> panels;
      for (std::size_t c = 0; c < charts.charts.size(); ++c) {
        if (charts.quantities[c] != file.prefix) continue;
        Chart& chart = charts.charts[c];
        panels.push_back(chart_svg(chart));
        if (file.log_beside) {
          chart.log_y = true;  // a band +-b is one line at b on |y|
          chart.title += ", log scale";
          chart.y_label = "|" + chart.y_label + "|";
          panels.push_back(chart_svg(chart));
        }
      }
      if (panels.empty()) continue;
      out.figures.push_back({fmt::format("{}-{}", file_safe(group.name), file.suffix),
                             figure_sheet_svg(fmt::format("{}: {}", group.name, file.what), panels,
                                              file.log_beside ? 2 : 1)});
    }
  }
}

void sweep_figures(const Json& report, const std::vector<MetricColumn>& metrics,
                   ReportFigures& out) {
  const RunsById runs = runs_by_id(report);
  std::set<std::string> drawn;
  for (const auto& grouping : report.value("aggregates", Json::array())) {
    const std::string sweep = grouping.at("sweep").get<std::string>();
    if (!drawn.insert(sweep).second) continue;  // the first grouping is the one the suite names
    std::string by;
    for (const auto& path : grouping.at("by")) {
      by += (by.empty() ? "" : ", ") + path.get<std::string>();
    }
    const std::vector<MetricColumn> shown =
        metrics.empty() ? sweep_figure_columns(report, sweep) : metrics;
    std::vector<std::string> boxes, distributions;
    for (const MetricColumn& column : shown) {
      MetricDistribution distribution = metric_distribution(grouping, runs, column);
      boxes.push_back(distribution_box_plot_svg(distribution, column));
      distributions.push_back(chart_svg(distribution.distribution));
    }
    const std::string title =
        fmt::format("sweep {} by {}", sweep, by.empty() ? std::string("all runs") : by);
    out.figures.push_back(
        {file_safe(sweep) + "-boxplot",
         figure_sheet_svg(title + ": box 25-75 %, whiskers to the furthest values within 1.5 IQR, "
                                  "dots beyond",
                          boxes, 2)});
    out.figures.push_back({file_safe(sweep) + "-distribution",
                           figure_sheet_svg(title + ": fraction of the finished runs with a value "
                                                    "at most x",
                                            distributions, 2)});
  }
}

}  // namespace

ReportFigures report_figures(const Json& report, const std::filesystem::path& report_directory,
                             const std::vector<MetricColumn>& metrics) {
  ReportFigures out;
  time_series_figures(report, report_directory, out);
  if (const auto figure = bound_check_figure(report)) {
    out.figures.push_back(
        {"bound-check", figure_sheet_svg("measured settling time against the declared bound",
                                         {chart_svg(figure->chart)}, 1)});
  }
  if (const auto figure = price_of_bound_figure(report)) {
    out.figures.push_back(
        {"price-of-bound",
         figure_sheet_svg("what a declared settling bound costs",
                          {chart_svg(figure->settling), chart_svg(figure->torque)}, 2)});
  }
  sweep_figures(report, metrics, out);
  return out;
}

}  // namespace ctrlbench
