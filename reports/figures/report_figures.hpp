// The figure files `ctrlbench plot` draws of a report, from the same figure model as the web
// page (reports/figures/): for each group of runs with time series (reports/figures/run_charts),
//   GROUP-tracking   the tracking error e_j of each joint, linear and |e_j| on a log scale beside;
//   GROUP-virtual    the virtual errors z_j (GROUP-sliding: the sliding variables s_j) that a
//                    controller publishes, linear and log;
//   GROUP-torque     the applied torque u_j, with the actuator limit;
// bound-check, when runs declare settling bounds (reports/figures/bound_check_figure);
// price-of-bound, when a controller runs at several bounds (reports/figures/price_of_bound_figure);
// and for each sweep, by its first grouping (the one its suite names), SWEEP-boxplot and
// SWEEP-distribution: a panel per metric (reports/figures/sweep_distributions).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/metrics/metric_declarations.hpp"

namespace ctrlbench {

struct FigureDrawing {
  std::string name;  ///< the file's name without its extension
  std::string svg;   ///< a standalone SVG document (reports/figures/figure_sheet.hpp)
};

struct ReportFigures {
  std::vector<FigureDrawing> figures;
  std::vector<std::string> problems;  ///< runs whose time series could not be read, and why
};

/// The figures of `report`, whose CSVs are in `report_directory`. `metrics`: the sweeps'
/// panels; empty: each sweep's sweep_figure_columns (reports/figures/sweep_figure_columns.hpp).
ReportFigures report_figures(const nlohmann::json& report,
                             const std::filesystem::path& report_directory,
                             const std::vector<MetricColumn>& metrics);

}  // namespace ctrlbench
