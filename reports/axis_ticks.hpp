// Where the axes of ctrlbench's SVG figures put their labelled ticks, for every figure alike (the
// web page's charts and box plots, a tuning's budget fronts).
#pragma once

#include <vector>

namespace ctrlbench {

/// The step between ticks of a linear axis: 1, 2 or 5 times a power of ten, giving about
/// `intervals` intervals over `span` (> 0).
double round_step(double span, int intervals);

/// The ticks of a log axis over [low, high] (0 < low < high): 1, 2 and 5 times each power of
/// ten inside it, only the powers when it spans three decades or more.
std::vector<double> decade_ticks(double low, double high);

}  // namespace ctrlbench
