// The bound check as a figure: each run's settling time in the first band against its initial
// error norm ||e(0)||, one series of markers per controller, each declared bound a dashed line.
// A predefined-time law keeps every marker under its line whatever the initial error; the x
// axis is logarithmic when the initial errors span a decade or more. Runs that did not settle
// have no marker; the caption counts them. When a controller runs at several declared bounds,
// every run is drawn as its settling time over its own bound, against one dashed line at 1 (a
// run without a bound in seconds is then left out).
#pragma once

#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "reports/figures/chart.hpp"

namespace ctrlbench {

struct BoundCheckFigure {
  Chart chart;
  std::string caption;
};

/// The figure of every run with a bound check and an initial error (sweep runs too); nullopt
/// when no run has both or no controller declares a bound.
std::optional<BoundCheckFigure> bound_check_figure(const nlohmann::json& report);

}  // namespace ctrlbench
