// The process's math kernels (core/math/math_kernels.hpp): every set within 4 ulp of a 64-bit-
// mantissa reference (glibc's long double functions, themselves within an ulp of their 64-bit
// precision, 2^11 times finer than a double's), lane-independent, and tanh exactly +-1 where the
// kernels skip it; CTRLBENCH_MATH refused when it names no set.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <random>
#include <vector>

#include "core/math/math_kernels.hpp"
#include "support/cli_command.hpp"
#include "support/portable_kernels.hpp"

using namespace ctrlbench;

namespace {

/// |value - reference| in units of the double spacing at the reference.
double ulps(double value, long double reference) {
  const double r = static_cast<double>(reference);
  if (std::isinf(r) || std::isnan(r))
    return value == r || (std::isnan(value) && std::isnan(r)) ? 0 : 1e9;
  const double spacing = std::nextafter(std::abs(r), INFINITY) - std::abs(r);
  return static_cast<double>(std::abs(static_cast<long double>(value) - reference) / spacing);
}

struct Function {
  const char* name;
  math_kernels::ArrayFunction math_kernels::KernelTable::*member;
  long double (*reference)(long double);
  double low, high;  ///< the arguments drawn (log: the exponent of 10)
};

long double reference_exp(long double x) { return std::exp(x); }
long double reference_log(long double x) { return std::log(x); }
long double reference_tanh(long double x) { return std::tanh(x); }
long double reference_sin(long double x) { return std::sin(x); }
long double reference_cos(long double x) { return std::cos(x); }

const std::vector<Function>& functions() {
  using T = math_kernels::KernelTable;
  static const std::vector<Function> kFunctions = {{"exp", &T::exp, reference_exp, -700.0, 700.0},
                                                   {"log", &T::log, reference_log, -300.0, 300.0},
                                                   {"tanh", &T::tanh, reference_tanh, -25.0, 25.0},
                                                   {"sin", &T::sin, reference_sin, -100.0, 100.0},
                                                   {"cos", &T::cos, reference_cos, -100.0, 100.0}};
  return kFunctions;
}

std::vector<double> arguments(const Function& f) {
  std::mt19937_64 random(20261224);
  std::uniform_real_distribution<double> uniform(f.low, f.high);
  std::vector<double> x;
  for (int k = 0; k < 20000; ++k) {
    const double u = uniform(random);
    x.push_back(std::string(f.name) == "log" ? std::pow(10.0, u) : u);
  }
  // The joint angles, errors and phases a run meets, and the edges.
  for (double v : {0.0, -0.0, 1e-300, 1.0, -1.0, 0.5, 3.14159, 20.0, -20.0, 1e-8}) {
    if (std::string(f.name) != "log" || v > 0.0) x.push_back(v);
  }
  return x;
}

}  // namespace

TEST_CASE("math kernels: every set within 4 ulp of a long-double reference", "[math]") {
  const test::KernelsRestored restore;
  for (const math_kernels::KernelSet set : math_kernels::available_sets()) {
    REQUIRE(math_kernels::select(set));
    const math_kernels::KernelTable& table = math_kernels::active();
    for (const Function& f : functions()) {
      const std::vector<double> x = arguments(f);
      std::vector<double> y(x.size());
      (table.*f.member)(x.data(), y.data(), static_cast<std::ptrdiff_t>(x.size()));
      double worst = 0.0;
      for (std::size_t i = 0; i < x.size(); ++i) {
        worst = std::max(worst, ulps(y[i], f.reference(static_cast<long double>(x[i]))));
      }
      INFO(table.description << " " << f.name << ": " << worst << " ulp at worst");
      CHECK(worst <= 4.0);
    }
  }
}

TEST_CASE("math kernels: an entry's value does not depend on its neighbours or position",
          "[math]") {
  const test::KernelsRestored restore;
  for (const math_kernels::KernelSet set : math_kernels::available_sets()) {
    REQUIRE(math_kernels::select(set));
    const math_kernels::KernelTable& table = math_kernels::active();
    for (const Function& f : functions()) {
      INFO(table.description << " " << f.name);
      const std::vector<double> x = arguments(f);
      std::vector<double> all(x.size());
      (table.*f.member)(x.data(), all.data(), static_cast<std::ptrdiff_t>(x.size()));
      // Every count from 1 to 9, at every offset of a window moving through the arguments.
      for (std::ptrdiff_t count = 1; count <= 9; ++count) {
        for (std::size_t start = 0; start + static_cast<std::size_t>(count) <= 200; start += 3) {
          double out[9];
          (table.*f.member)(x.data() + start, out, count);
          for (std::ptrdiff_t k = 0; k < count; ++k) {
            REQUIRE(std::memcmp(&out[k], &all[start + static_cast<std::size_t>(k)], 8) == 0);
          }
        }
      }
      // In place, as the callers use them.
      std::vector<double> in_place = x;
      (table.*f.member)(in_place.data(), in_place.data(), static_cast<std::ptrdiff_t>(x.size()));
      CHECK(std::memcmp(in_place.data(), all.data(), 8 * all.size()) == 0);
    }
  }
}

TEST_CASE("math kernels: tanh is exactly +-1 from |x| = 20 on in every set", "[math]") {
  // The kernels skip a call whose entries all lie there: the skipped values must be the ones
  // the kernel gives.
  const test::KernelsRestored restore;
  for (const math_kernels::KernelSet set : math_kernels::available_sets()) {
    REQUIRE(math_kernels::select(set));
    const math_kernels::KernelTable& table = math_kernels::active();
    INFO(table.description);
    std::vector<double> x;
    for (double v = 20.0; v < 1e300; v *= 1.0 + 1.0 / 64.0) {
      x.push_back(v);
      x.push_back(-v);
    }
    x.push_back(INFINITY);
    x.push_back(-INFINITY);
    // One entry below 20 in every call, so that the kernel runs on all of them.
    std::vector<double> mixed;
    for (double v : x) {
      mixed.push_back(v);
      mixed.push_back(0.5);
    }
    std::vector<double> y(mixed.size());
    table.tanh(mixed.data(), y.data(), static_cast<std::ptrdiff_t>(mixed.size()));
    for (std::size_t i = 0; i < mixed.size(); i += 2) {
      INFO("x = " << mixed[i]);
      REQUIRE(y[i] == std::copysign(1.0, mixed[i]));
    }
  }
}

TEST_CASE("math kernels: the provenance names the set, and CTRLBENCH_MATH names one or is refused",
          "[math][cli]") {
  const test::KernelsRestored restore;
  REQUIRE(math_kernels::select(math_kernels::KernelSet::kNative));
  CHECK(math_kernels::description() == std::string(math_kernels::active().description));
  CHECK(math_kernels::environment_problem().empty());
  REQUIRE(::setenv("CTRLBENCH_MATH", "portable", 1) == 0);
  CHECK(math_kernels::environment_problem().empty());
  REQUIRE(::setenv("CTRLBENCH_MATH", "fast", 1) == 0);
  const std::string problem = math_kernels::environment_problem();
  CHECK(problem ==
        "CTRLBENCH_MATH=fast: not a set of math kernels; allowed: portable, native (or unset, "
        "which is native)");
  const test::CommandResult refused = test::ctrlbench_command({"list", "controllers"});
  ::unsetenv("CTRLBENCH_MATH");
  CHECK(refused.code == 2);
  CHECK(refused.err == "error: " + problem + "\n");
  CHECK(refused.out.empty());
}
