// The budget fronts of a tuned.json (docs/tuning.md, Fronts): a section tuned once per bound of
// one budget becomes, per controller, a curve of the best objective against the bound. The table
// gives each (controller, bound) its training and held-out objective, the bootstrap interval of
// the latter over the test cases, and the budget's value reached; the figure draws the held-out
// objective against the bound, one curve per controller, with those intervals as error bars.
// Drawn as SVG here, as the convergence figures are, so the tuning's page and
// `ctrlbench plot tuned.json` need nothing but ctrlbench and give the same bytes.
#pragma once

#include <string>
#include <vector>

#include "reports/comparison_table.hpp"
#include "tuning/tuned_file.hpp"

namespace ctrlbench {

/// The fronts of `tuned`, by the id written in the suite, in order.
std::vector<std::string> budget_front_ids(const TunedFile& tuned);

/// The sections (points) of front `id`, in increasing bound.
std::vector<const TunedSection*> budget_front_points(const TunedFile& tuned, const std::string& id);

/// One row per controller and bound: controller, bound, feasible, train objective, test
/// objective, its 95 % interval, the budget's value on the training and on the test cases, the
/// test cases over the bound, and the evaluations spent.
ComparisonTable budget_front_table(const TunedFile& tuned, const std::string& id);

/// The figure: held-out objective against the bound, per controller, with error bars; a
/// hollow marker where the tuning met the budget on no evaluated point (the least violating
/// gains). Axes are logarithmic where the values span more than a decade.
std::string budget_front_svg(const TunedFile& tuned, const std::string& id);

}  // namespace ctrlbench
