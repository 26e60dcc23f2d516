// Holm's step-down adjustment against a worked example: four hypotheses with p = 0.01, 0.04,
// 0.03 and 0.005 at alpha = 0.05 (the example of the Wikipedia article "Holm-Bonferroni
// method"; R's p.adjust(c(0.01, 0.04, 0.03, 0.005), "holm") gives 0.03 0.06 0.06 0.02). Sorted,
// 0.005 * 4 = 0.02, 0.01 * 3 = 0.03, 0.03 * 2 = 0.06, 0.04 * 1 = 0.04 -> 0.06 by monotonicity:
// H1 and H4 are rejected, H2 and H3 are not.
#include <catch2/catch.hpp>

#include "core/statistics/holm_adjustment.hpp"

using namespace ctrlbench;

TEST_CASE("holm: the worked example, in the order given", "[statistics]") {
  const std::vector<double> adjusted = holm_adjusted({0.01, 0.04, 0.03, 0.005});
  REQUIRE(adjusted.size() == 4);
  CHECK(adjusted[0] == Approx(0.03));
  CHECK(adjusted[1] == Approx(0.06));
  CHECK(adjusted[2] == Approx(0.06));
  CHECK(adjusted[3] == Approx(0.02));
  // Monotone (0.6 * 1 is raised to 0.4 * 2), at most 1, and a single p-value is its own
  // adjustment.
  CHECK(holm_adjusted({0.4, 0.6})[1] == Approx(0.8));
  CHECK(holm_adjusted({0.7, 0.6})[0] == 1.0);
  CHECK(holm_adjusted({0.2})[0] == 0.2);
  CHECK(holm_adjusted({}).empty());
}
