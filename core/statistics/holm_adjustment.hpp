// Holm's step-down adjustment of m p-values for multiple comparisons (Holm 1979): sorted
// ascending, p_(i) becomes max over j <= i of min(1, (m - j + 1) p_(j)). Rejecting the
// hypotheses whose adjusted p-value is at most alpha controls the family-wise error rate at
// alpha, with no assumption on how the tests depend on each other (docs/statistics.md).
#pragma once

#include <vector>

namespace ctrlbench {

/// The adjusted p-values, in the order given.
std::vector<double> holm_adjusted(const std::vector<double>& p_values);

}  // namespace ctrlbench
