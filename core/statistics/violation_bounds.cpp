#include "core/statistics/violation_bounds.hpp"

#include <boost/math/distributions/binomial.hpp>

namespace ctrlbench {

double clopper_pearson_upper(std::uint64_t cases, std::uint64_t violations, double confidence) {
  if (cases == 0 || violations >= cases) return 1.0;
  return boost::math::binomial_distribution<>::find_upper_bound_on_p(
      static_cast<double>(cases), static_cast<double>(violations), 1.0 - confidence);
}

double convex_scenario_epsilon(std::uint64_t training_cases, std::uint64_t decision_variables,
                               double confidence) {
  if (decision_variables == 0 || training_cases <= decision_variables - 1) return 1.0;
  return clopper_pearson_upper(training_cases, decision_variables - 1, confidence);
}

}  // namespace ctrlbench
