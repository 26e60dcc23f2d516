// The time-series charts of a report's runs, per group of runs as `ctrlbench plot` groups them
// (the runs' "group", else the runs that share plant, reference, disturbance and initial state):
// the tracking error e_j of each joint, with the settling bands and each declared bound drawn as
// dashed lines as in the paper's figures (and |e_j| on a log scale on the page), and the applied
// torque u_j with the actuator limit. Runs of a sweep are left out (their CSVs are not written;
// the sweep's page shows its distributions). Each series is downsampled by its min/max envelope.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "reports/web/chart.hpp"

namespace ctrlbench {

struct RunGroup {
  std::string name;  ///< the runs' group, a run's id when alone, else "scenario-N"
  std::vector<const nlohmann::json*> runs;
};

/// The runs of `report` that are not in a sweep, grouped, in the order each group first appears.
std::vector<RunGroup> group_runs(const nlohmann::json& report);

struct GroupCharts {
  std::vector<Chart> charts;
  std::vector<std::string> captions;
  std::vector<std::string> problems;  ///< runs whose time series could not be read, and why
};

/// The group's charts, from the runs' CSVs in `report_directory`, each series reduced to
/// `buckets` min/max buckets over the group's time span.
GroupCharts group_charts(const RunGroup& group, const std::filesystem::path& report_directory,
                         std::size_t buckets);

}  // namespace ctrlbench
