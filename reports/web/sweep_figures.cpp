#include "reports/web/sweep_figures.hpp"

#include <fmt/format.h>

#include "reports/table_formats.hpp"

namespace ctrlbench {

std::string sweep_distribution_figures(const nlohmann::json& grouping, const RunsById& runs,
                                       const std::vector<MetricColumn>& metrics,
                                       const std::string& anchor) {
  std::string out;
  for (const MetricColumn& column : metrics) {
    const MetricDistribution distribution = metric_distribution(grouping, runs, column);
    const std::string& axis = distribution.axis;
    out += fmt::format("<div class=\"charts\" id=\"{}-{}\">\n", html_escape(anchor),
                       html_escape(column.name));
    out += fmt::format(
        "<figure>{}<figcaption>{} per group: box from the first to the third quartile, the "
        "median a bar, whiskers to the furthest values within 1.5 interquartile ranges, dots "
        "beyond; hover a box for its numbers.</figcaption></figure>\n",
        distribution_box_plot_svg(distribution, column), html_escape(axis));
    out += chart_figure(distribution.distribution,
                        fmt::format("{}: fraction of the runs that finished with a value at most "
                                    "x; a curve that stays below 1 has runs without a value "
                                    "(unsettled).",
                                    axis));
    out += "</div>\n";
  }
  return out;
}

}  // namespace ctrlbench
