// Box-plot summaries worked out by hand with quantiles of definition 7 (rank q (n - 1) from 0,
// linear between order statistics) and Tukey's 1.5 IQR fences.
#include <catch2/catch.hpp>

#include "core/analysis/box_summary.hpp"

using namespace ctrlbench;

TEST_CASE("the quartiles whiskers and outliers of a box", "[analysis]") {
  // 1..9: ranks 2, 4, 6 give 3, 5, 7; IQR 4, fences -3 and 13: no outlier.
  const BoxSummary plain = box_summary({9, 1, 8, 2, 7, 3, 6, 4, 5});
  CHECK(plain.count == 9);
  CHECK(plain.q1 == 3.0);
  CHECK(plain.median == 5.0);
  CHECK(plain.q3 == 7.0);
  CHECK(plain.low_whisker == 1.0);
  CHECK(plain.high_whisker == 9.0);
  CHECK(plain.outliers.empty());

  // 1..9 and 100: ranks 2.25, 4.5, 6.75 give 3.25, 5.5, 7.75; IQR 4.5, upper fence 14.5:
  // 100 is beyond, the whisker ends at 9.
  const BoxSummary with_outlier = box_summary({1, 2, 3, 4, 5, 6, 7, 8, 9, 100});
  CHECK(with_outlier.q1 == Approx(3.25));
  CHECK(with_outlier.median == Approx(5.5));
  CHECK(with_outlier.q3 == Approx(7.75));
  CHECK(with_outlier.high_whisker == 9.0);
  CHECK(with_outlier.low_whisker == 1.0);
  CHECK(with_outlier.outliers == std::vector<double>{100.0});
}
