// The certificate of a tuned budget: after tuning, each budget of aggregate max (a bound on every
// case) is a falsify requirement, searched over the support of the tuning section's test
// distribution (the box of its test sweep's random axes) around the controller's test run with
// its tuned gains. Early stopping is off, so the search reports the worst case it found, not the
// first violation. A "robust" tuning adds the worst cases that broke a budget to its training
// cases and tunes again (tuning/certified_tuning.hpp). docs/tuning.md, Certify.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/suite/suite.hpp"
#include "falsification/falsify_plan.hpp"
#include "tuning/tuning_definition.hpp"

namespace ctrlbench {

/// The requirement a budget puts on every case: metric <= at_most, or the per-joint form.
Requirement budget_requirement(const CaseMetric& budget);

struct BudgetSearch {
  std::size_t budget = 0;  ///< index into the section's budgets
  Requirement requirement;
  FalsifyJobResult found;
  /// The worst case's run, as the suite writes runs (the tuned gains in it), when it broke the
  /// budget: a training case for the next round of a robust tuning.
  nlohmann::json counterexample;
  nlohmann::json inputs;  ///< what the worst case set, by axis path
};

struct TuningCertificate {
  std::vector<BudgetSearch> budgets;
  /// {"box", "search", "confidence", "budgets": [{"budget", "requirement", "violated",
  /// "success", "worst", "replicates", "random"}]}
  nlohmann::json json;

  bool violated() const;
};

/// \brief Checks, before anything runs, that every controller's test run of `section` accepts
/// the certificate box's extremes (SearchBox::check_extremes). Throws InputError at the axis.
void check_certificate_box(const TuningDefinition& section, const Suite& suite);

/// \brief Falsifies each budget of aggregate max of `section` for its controller `controller`
/// with the controller parameters `params` (the tuned entry's), over `section.certify->box`
/// around that controller's run of the test sweep. Throws InputError when a case of the box is
/// refused by a run (checked at the box's extremes first).
TuningCertificate certify_budgets(const TuningDefinition& section, std::size_t controller,
                                  const Suite& suite, const nlohmann::json& params);

}  // namespace ctrlbench
