// The min/max envelope against a brute-force pass over each bucket's samples, and the property
// that makes it fit for display: a one-sample peak survives, where taking every k-th sample
// loses it.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "reports/figures/min_max_envelope.hpp"

using namespace ctrlbench;

TEST_CASE("each bucket keeps its lowest and highest sample in the order they came",
          "[reports][web]") {
  std::mt19937 random(7);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::vector<double> t, v;
  for (int i = 0; i <= 10000; ++i) {
    t.push_back(i * 1e-3);
    v.push_back(std::sin(t.back()) + 0.1 * noise(random));
  }
  const std::size_t buckets = 137;
  const Envelope envelope = min_max_envelope({{&t, &v}}, 0.0, 10.0, buckets);
  REQUIRE(envelope.x.size() == 2 * buckets);
  REQUIRE(envelope.values.size() == 1);
  const double width = 10.0 / buckets;
  for (std::size_t b = 0; b < buckets; ++b) {
    // Brute force: the samples with t in [b w, (b + 1) w), the last bucket closed.
    double low = INFINITY, high = -INFINITY;
    std::size_t low_at = 0, high_at = 0;
    for (std::size_t i = 0; i < t.size(); ++i) {
      const auto k = std::min<std::size_t>(buckets - 1, static_cast<std::size_t>(t[i] / width));
      if (k != b) continue;
      if (v[i] < low) low = v[i], low_at = i;
      if (v[i] > high) high = v[i], high_at = i;
    }
    const double first = low_at <= high_at ? low : high;
    const double second = low_at <= high_at ? high : low;
    CHECK(envelope.values[0][2 * b] == first);
    CHECK(envelope.values[0][2 * b + 1] == second);
    CHECK(envelope.x[2 * b] == Approx((b + 0.25) * width));
    CHECK(envelope.x[2 * b + 1] == Approx((b + 0.75) * width));
  }
}

TEST_CASE("a peak one sample wide survives the envelope but not decimation", "[reports][web]") {
  std::vector<double> t, v;
  for (int i = 0; i <= 10000; ++i) {
    t.push_back(i * 1e-3);
    v.push_back(i == 4321 ? 5.0 : 0.0);
  }
  const Envelope envelope = min_max_envelope({{&t, &v}}, 0.0, 10.0, 500);
  const auto& values = envelope.values[0];
  CHECK(*std::max_element(values.begin(), values.end()) == 5.0);
  // Every 20th sample, the same 500 points' worth: the peak is gone.
  double decimated = 0.0;
  for (std::size_t i = 0; i < v.size(); i += 20) decimated = std::max(decimated, v[i]);
  CHECK(decimated == 0.0);
}

TEST_CASE("series on different grids share one x and a bucket without samples is NaN",
          "[reports][web]") {
  const std::vector<double> fine_t{0.0, 0.5, 1.0, 1.5, 2.0, 2.5, 3.0, 3.5, 4.0};
  const std::vector<double> fine_v{0, 1, 2, 3, 4, 5, 6, 7, 8};
  const std::vector<double> coarse_t{0.0, 4.0};  // a diverged run ending early would look alike
  const std::vector<double> coarse_v{-1.0, -2.0};
  const Envelope e = min_max_envelope({{&fine_t, &fine_v}, {&coarse_t, &coarse_v}}, 0.0, 4.0, 4);
  REQUIRE(e.values.size() == 2);
  // Buckets [0,1) [1,2) [2,3) [3,4]: the last one holds t = 4.
  CHECK(e.values[0] == std::vector<double>{0, 1, 2, 3, 4, 5, 6, 8});
  CHECK(e.values[1][0] == -1.0);
  CHECK(e.values[1][1] == -1.0);
  CHECK(std::isnan(e.values[1][2]));
  CHECK(std::isnan(e.values[1][5]));
  CHECK(e.values[1][6] == -2.0);
}
