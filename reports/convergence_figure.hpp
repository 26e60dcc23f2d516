// A tuning's convergence as an SVG line chart: the best feasible objective after each
// evaluation, against the evaluation count, as a step line (it only falls). Drawn here rather
// than by the figure script, so a tuning's page needs nothing but ctrlbench: the same tuned.json
// gives the same bytes. The objective axis is logarithmic when the values span more than a
// decade; evaluations before the first feasible one leave the line out.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "tuning/tuned_file.hpp"

namespace ctrlbench {

/// \param convergence a controller's best feasible objective after each evaluation (none
/// before the first feasible one)
/// \param local_start the 1-based evaluation that began the local stage (0: none), drawn as a
/// dashed line
std::string convergence_svg(const std::vector<std::optional<double>>& convergence,
                            std::uint64_t local_start, const std::string& title);

/// Every controller's convergence figure of a tuned.json (whose shape was checked, so ids and
/// types are names): {"convergence-SECTION-TYPE.svg", its SVG}, in the file's order.
std::vector<std::pair<std::string, std::string>> tuning_convergence_figures(const TunedFile& tuned);

}  // namespace ctrlbench
