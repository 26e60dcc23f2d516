// One self-contained HTML page for a falsification (`ctrlbench falsify`, DIR/index.html): per
// section the box searched and the search, a table of what each job found beside its random
// baseline, and per job its worst case: the values it set, its tracking error with the settling
// band and the bound (the requirement's) drawn, its torque, and the lowest margin after each run
// of every search and random replicate, so that a reader sees how fast the search found what it
// found and what sampling found with the same runs.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/sim/simulation_outcome.hpp"
#include "core/sim/trajectory_log.hpp"

namespace ctrlbench {

/// A worst case's time series, reduced for the page.
struct WorstCaseSeries {
  std::string status;  ///< how the run ended: "ok", "diverged", ...
  std::vector<double> t;
  std::vector<std::vector<double>> error;   ///< per joint, one per t
  std::vector<std::vector<double>> torque;  ///< per joint, one per t
};

/// The run's tracking error and applied torque, each reduced by its min/max envelope.
WorstCaseSeries worst_case_series_of(const TrajectoryLog& log, RunStatus status);

/// \param falsified the falsified.json document
/// \param worst each job's worst case run again (in the document's job order, section by
///        section); none for a job without a case
std::string render_falsify_page(const nlohmann::json& falsified,
                                const std::vector<std::optional<WorstCaseSeries>>& worst);

}  // namespace ctrlbench
