#include "core/analysis/box_summary.hpp"

#include <algorithm>

#include "core/metrics/sample_statistics.hpp"

namespace ctrlbench {

BoxSummary box_summary(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  BoxSummary s;
  s.count = values.size();
  s.q1 = quantile_of_sorted(values, 0.25);
  s.median = quantile_of_sorted(values, 0.5);
  s.q3 = quantile_of_sorted(values, 0.75);
  const double reach = 1.5 * (s.q3 - s.q1);
  s.low_whisker = s.q1;
  s.high_whisker = s.q3;
  for (const double v : values) {
    if (v < s.q1 - reach || v > s.q3 + reach) {
      s.outliers.push_back(v);
      continue;
    }
    s.low_whisker = std::min(s.low_whisker, v);
    s.high_whisker = std::max(s.high_whisker, v);
  }
  return s;
}

nlohmann::json BoxSummary::to_json() const {
  return {{"count", count},
          {"q1", q1},
          {"median", median},
          {"q3", q3},
          {"low_whisker", low_whisker},
          {"high_whisker", high_whisker},
          {"outliers", outliers}};
}

}  // namespace ctrlbench
