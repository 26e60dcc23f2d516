// A tuning job with its certificate (docs/tuning.md, Certify): the controller tuned on its
// training cases (tuning/tuning_job.hpp), then each tuned budget of aggregate max falsified over
// the support of the test distribution (falsification/budget_certificate.hpp). Beside the
// worst case found, the entry gets per budget the held-out violations with their exact upper
// bound at the section's confidence, and the scenario approach's epsilon for a convex program as
// a reference (core/statistics/violation_bounds.hpp).
//
// With "robust": {"rounds": R}, counterexample-guided tuning: while the certificate found a
// violation and rounds are left, the worst case of each broken budget joins the training cases
// and the controller is tuned again, warm-started from the gains before, with a quarter of the
// global evaluations (as a warm point of a budget front) and all the local ones. Every round is
// recorded: the cases it added, its training objective, each budget's worst margin; and the
// held-out violations of the first round's gains beside the last's.
#pragma once

#include <cstddef>
#include <vector>

#include "core/suite/suite.hpp"
#include "tuning/tuning_job.hpp"

namespace ctrlbench {

/// \brief run_tuning_job, then the section's certificate, and for a robust section its rounds.
/// The entry gains "certificate" (and "robust"). Requires `section.certify`.
TuningJobResult run_certified_tuning_job(const TuningDefinition& section, std::size_t controller,
                                         const Suite& suite,
                                         const std::vector<const RunSpec*>& training,
                                         const std::vector<const RunSpec*>& test,
                                         const TunerOptions& options);

}  // namespace ctrlbench
