// Upper bounds, at a confidence 1 - beta, on the probability that a new case drawn from a
// distribution breaks a requirement, from cases drawn from it:
// - held out: v of M cases, drawn independently of the decision (the tuned gains), broke it.
//   The exact Clopper-Pearson (1934) upper limit p_u solves P(X <= v) = beta for
//   X ~ Binomial(M, p_u): with probability at least 1 - beta, the violation probability is at
//   most p_u. It assumes only that the M cases are i.i.d. from the distribution and were not
//   used to choose the decision.
// - the scenario approach for a convex program (Campi and Garatti 2008): a decision of d
//   variables that meets N i.i.d. training cases violates a new one with probability above
//   epsilon with confidence at most sum_{i<d} C(N, i) eps^i (1 - eps)^(N - i) = P(X <= d - 1),
//   X ~ Binomial(N, eps); epsilon solves that tail = beta, the Clopper-Pearson limit of d - 1 of
//   N. It holds for convex programs only: tuning gains is not one, so ctrlbench reports it as a
//   reference, never as a guarantee (docs/tuning.md, Certify).
#pragma once

#include <cstdint>

namespace ctrlbench {

/// The exact upper limit on a binomial probability from `violations` of `cases` trials, at
/// confidence `confidence` (one-sided); 1 when every case broke it.
double clopper_pearson_upper(std::uint64_t cases, std::uint64_t violations, double confidence);

/// Campi and Garatti's (2008) epsilon for `training_cases` scenarios and `decision_variables`
/// variables at confidence `confidence`; 1 when there are no more cases than variables.
double convex_scenario_epsilon(std::uint64_t training_cases, std::uint64_t decision_variables,
                               double confidence);

}  // namespace ctrlbench
