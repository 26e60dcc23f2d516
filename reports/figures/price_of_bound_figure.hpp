// What a declared settling bound costs, for each controller run at several bounds (a sweep of
// its Ts, as benchmarks/suites/price-of-ts.json): against the declared bound T, the worst
// measured settling time over the controller's runs at T as a fraction of T (at most 1 where
// the bound holds on every case), and the largest peak torque |u| those runs needed (log scale).
// A shorter bound is bought with torque; the figure shows the rate. Runs that failed or did not
// settle have no marker in the first chart; the caption counts them per controller.
#pragma once

#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "reports/figures/chart.hpp"

namespace ctrlbench {

struct PriceOfBoundFigure {
  Chart settling;  ///< worst settling time / declared bound, a marker per (controller, bound)
  Chart torque;    ///< the largest peak torque per (controller, bound), |u| on a log scale
  std::string caption;
};

/// The figure of the controllers that declare two or more distinct bounds [s] in `report`'s
/// runs (sweep runs too); nullopt when none does.
std::optional<PriceOfBoundFigure> price_of_bound_figure(const nlohmann::json& report);

}  // namespace ctrlbench
