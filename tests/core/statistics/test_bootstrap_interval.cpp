// The percentile bootstrap interval of a median: its coverage over many synthetic samples from
// a known distribution, and its reproducibility from the seed.
#include <catch2/catch.hpp>

#include <random>

#include "core/statistics/bootstrap_interval.hpp"

using namespace ctrlbench;

TEST_CASE("bootstrap: the 95 % interval covers the true median in 93 to 97 % of 1000 trials",
          "[statistics]") {
  // Paired differences d = 0.3 + e, e standard normal (median 0.3), 60 pairs per trial; 2000
  // resamples per interval (the default is 10 000; coverage does not depend on it beyond
  // Monte Carlo noise, and the test stays short).
  std::mt19937_64 random(42);
  std::normal_distribution<double> noise(0.0, 1.0);
  const double true_median = 0.3;
  int covered = 0;
  const int trials = 1000;
  for (int trial = 0; trial < trials; ++trial) {
    std::vector<double> d(60);
    for (double& v : d) v = true_median + noise(random);
    const BootstrapInterval interval =
        bootstrap_median_interval(d, 0.95, 2000, static_cast<std::uint64_t>(trial) + 1);
    REQUIRE(interval.low <= interval.high);
    if (interval.low <= true_median && true_median <= interval.high) ++covered;
  }
  INFO(covered << " of " << trials << " intervals cover the median");
  CHECK(covered >= 930);
  CHECK(covered <= 970);
}

TEST_CASE("bootstrap: the same sample and seed give the same interval, and infinities sort last",
          "[statistics]") {
  const std::vector<double> d = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10};
  const BootstrapInterval a = bootstrap_median_interval(d, 0.95, 1000, 7);
  const BootstrapInterval b = bootstrap_median_interval(d, 0.95, 1000, 7);
  CHECK(a.low == b.low);
  CHECK(a.high == b.high);
  CHECK(a.low >= 1.0);
  CHECK(a.high <= 10.0);
  // Most values infinite (failed runs): the median and its interval are +inf.
  const double inf = std::numeric_limits<double>::infinity();
  const BootstrapInterval failed =
      bootstrap_median_interval({inf, inf, inf, inf, 1.0}, 0.9, 500, 1);
  CHECK(failed.high == inf);
  CHECK_THROWS(bootstrap_median_interval({}, 0.95, 10, 1));
}
