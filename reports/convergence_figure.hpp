// A tuning's convergence as an SVG line chart: the best feasible objective after each
// evaluation, against the evaluation count, as a step line (it only falls). Drawn here rather
// than by the figure script, so a tuning's page needs nothing but ctrlbench: the same tuned.json
// gives the same bytes. The objective axis is logarithmic when the values span more than a
// decade; evaluations before the first feasible one leave the line out.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

namespace ctrlbench {

/// \param convergence tuned.json's "convergence" of one controller: a number or null per
/// evaluation
/// \param local_start the 1-based evaluation that began the local stage (0: none), drawn as a
/// dashed line
std::string convergence_svg(const nlohmann::json& convergence, long long local_start,
                            const std::string& title);

/// Every controller's convergence figure of a tuned.json (whose shape was checked, so ids and
/// types are names): {"convergence-SECTION-TYPE.svg", its SVG}, in the file's order.
std::vector<std::pair<std::string, std::string>> tuning_convergence_figures(
    const nlohmann::json& tuned);

}  // namespace ctrlbench
