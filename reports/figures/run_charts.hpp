// The time-series charts of a report's runs, per group of runs (the runs' "group", else the runs
// that share plant, reference, disturbance and initial state), for the web page and `ctrlbench
// plot` alike: the tracking error e_j of each joint, with the settling bands and each declared
// bound drawn as dashed lines as in the paper's figures, the virtual errors z_j or sliding
// variables s_j a controller publishes, and the applied torque u_j with the actuator limit. Runs of
// a sweep are left out (their CSVs are not written; the sweep's page shows its distributions). Each
// series is downsampled by its min/max envelope.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "reports/figures/chart.hpp"

namespace ctrlbench {

struct RunGroup {
  std::string name;  ///< the runs' group, a run's id when alone, else "scenario-N"
  std::vector<const nlohmann::json*> runs;
};

/// The runs of `report` that are not in a sweep, grouped, in the order each group first appears.
std::vector<RunGroup> group_runs(const nlohmann::json& report);

struct GroupCharts {
  std::vector<Chart> charts;
  std::vector<std::string> quantities;  ///< each chart's CSV column prefix
  std::vector<std::string> captions;
  std::vector<std::string> problems;  ///< runs whose time series could not be read, and why
};

/// The group's charts, from the runs' CSVs in `report_directory`, each series reduced to
/// `buckets` min/max buckets over the group's time span: per quantity in `quantities` (CSV
/// column prefixes: "e" tracking error, "z" virtual error, "s" sliding variable, "u" applied
/// torque), a chart per joint that some run of the group logs. Each CSV is read once.
GroupCharts group_charts(const RunGroup& group, const std::filesystem::path& report_directory,
                         std::size_t buckets, const std::vector<std::string>& quantities);

}  // namespace ctrlbench
