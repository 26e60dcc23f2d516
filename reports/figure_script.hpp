// The figures are drawn by matplotlib from reports/plot_report.py; this finds Python, checks that
// matplotlib is there, and runs the script on a report. Python is CTRLBENCH_PYTHON, else Debian's
// /usr/bin/python3 (which python3-matplotlib serves), else python3 on the PATH. The script is
// CTRLBENCH_PLOT_SCRIPT, else the installed share/ctrlbench/plot_report.py next to the
// executable, else the source tree's.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace ctrlbench {

struct FigureRun {
  bool ok = false;
  std::string problem;                       ///< why no figures were drawn, with how to fix it
  std::vector<std::filesystem::path> files;  ///< the figure files written
};

/// Each figure as PNG and SVG (`ctrlbench plot`); `sweeps` are the numbers of the sweeps' box
/// plots (reports/sweep_figure_data.hpp).
FigureRun draw_figures(const std::filesystem::path& report, const std::filesystem::path& out_dir,
                       const nlohmann::json& sweeps);

}  // namespace ctrlbench
