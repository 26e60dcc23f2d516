// The shared fractional powers (core/math/sig.hpp, core/math/sig_powers.hpp) against std::pow,
// which is correctly rounded to within one ulp, over thirty decades, signs and exact zeros.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "core/math/sig.hpp"
#include "core/math/sig_powers.hpp"
#include "core/math/vector_math.hpp"

using namespace ctrlbench;

namespace {

double reference_sig(double x, double a) {
  return x == 0.0 ? 0.0 : std::copysign(std::pow(std::abs(x), a), x);
}

std::vector<double> samples() {
  std::vector<double> x = {0.0, -0.0, 1.0, -1.0, 1e-300, -1e-300, 5e-324};
  for (int k = -150; k <= 150; ++k) {
    const double v = std::pow(10.0, k / 10.0) * (1.0 + 0.37 * (k % 3));
    x.push_back(v);
    x.push_back(-v);
  }
  return x;
}

}  // namespace

TEST_CASE("sig and sig_pair equal pow() to 1e-13 relative, and 0 at 0", "[sig]") {
  for (double g : {5.0 / 13.0, 0.1, 0.9}) {
    for (double x : samples()) {
      INFO("x = " << x << ", g = " << g);
      const SigPair p = sig_pair(x, g);
      CHECK(p.low == Approx(reference_sig(x, 1.0 - g)).epsilon(1e-13).margin(0.0));
      CHECK(p.high == Approx(reference_sig(x, 1.0 + g)).epsilon(1e-13).margin(1e-320));
      CHECK(sig(x, 1.0 + g) == Approx(reference_sig(x, 1.0 + g)).epsilon(1e-13).margin(1e-320));
      if (x == 0.0) CHECK((p.low == 0.0 && p.high == 0.0));
    }
  }
}

TEST_CASE("sig_pairs over arrays (odd lengths included) equals sig_pair entry by entry", "[sig]") {
  const std::vector<double> x = samples();
  const double g = 5.0 / 13.0;
  for (std::size_t n : {std::size_t{1}, std::size_t{2}, std::size_t{3}, std::size_t{7}, x.size()}) {
    std::vector<double> low(n), high(n);
    sig_pairs(x.data(), static_cast<Eigen::Index>(n), g, low.data(), high.data());
    for (std::size_t i = 0; i < n; ++i) {
      INFO("x = " << x[i]);
      CHECK(low[i] == Approx(reference_sig(x[i], 1.0 - g)).epsilon(1e-13).margin(0.0));
      CHECK(high[i] == Approx(reference_sig(x[i], 1.0 + g)).epsilon(1e-13).margin(1e-320));
    }
  }
  const double nan[2] = {std::nan(""), 1.0};
  double low[2], high[2];
  sig_pairs(nan, 2, g, low, high);
  CHECK((std::isnan(low[0]) && std::isnan(high[0])));
  CHECK(low[1] == 1.0);
}

TEST_CASE("non_negative_powers and the elementwise functions match their std:: forms", "[sig]") {
  const std::vector<double> x = {0.0, 1e-12, 0.3, 1.0, 2.5, 40.0, 1e9};
  std::vector<double> out(x.size());
  non_negative_powers(x.data(), static_cast<Eigen::Index>(x.size()), 1.4, out.data());
  for (std::size_t i = 0; i < x.size(); ++i) {
    CHECK(out[i] == Approx(std::pow(x[i], 1.4)).epsilon(1e-13).margin(0.0));
  }
  const std::vector<double> y = {-30.0, -2.0, -0.5, 0.0, 1e-9, 0.7, 3.0, 19.5, 700.0};
  const auto n = static_cast<Eigen::Index>(y.size());
  std::vector<double> e(y.size()), t(y.size()), s(y.size()), c(y.size());
  vector_math::exp_each(y.data(), e.data(), n);
  vector_math::tanh_each(y.data(), t.data(), n);
  vector_math::sin_each(y.data(), s.data(), n);
  vector_math::cos_each(y.data(), c.data(), n);
  for (std::size_t i = 0; i < y.size(); ++i) {
    INFO("y = " << y[i]);
    CHECK(e[i] == Approx(std::exp(y[i])).epsilon(1e-15));
    CHECK(t[i] == Approx(std::tanh(y[i])).epsilon(1e-15).margin(1e-300));
    CHECK(s[i] == Approx(std::sin(y[i])).epsilon(1e-15).margin(1e-15));
    CHECK(c[i] == Approx(std::cos(y[i])).epsilon(1e-15).margin(1e-15));
  }
}

TEST_CASE("tanh_each: pairs beyond |x| = 20 are exactly +-1, others the kernel's value", "[sig]") {
  // Mixed pairs (one entry below 20) still go through the kernel; the skipped pairs give what
  // correctly rounded tanh gives there: tanh(20) = 1 - 8.5e-18 rounds to 1.
  const std::vector<double> x = {20.0,  -20.0, 35.5,  -1e300, INFINITY, -INFINITY, 19.99,  25.0,
                                 -0.75, 1e-12, -19.5, 20.5,   60.0,     0.0,       19.0625};
  std::vector<double> t(x.size());
  vector_math::tanh_each(x.data(), t.data(), static_cast<Eigen::Index>(x.size()));
  for (std::size_t i = 0; i < x.size(); ++i) {
    INFO("x = " << x[i]);
    if (std::abs(x[i]) >= 20.0) {
      CHECK(t[i] == std::copysign(1.0, x[i]));
    } else {
      CHECK(t[i] == Approx(std::tanh(x[i])).epsilon(4e-16).margin(1e-300));
    }
  }
}
