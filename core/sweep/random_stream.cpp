#include "core/sweep/random_stream.hpp"

#include <cmath>
#include <numbers>

namespace ctrlbench {

double RandomStream::normal(double mean, double deviation) {
  // Box-Muller; 1 - u lies in (0, 1], so the logarithm is finite.
  const double u1 = 1.0 - uniform01();
  const double u2 = uniform01();
  return mean + deviation * std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

double RandomStream::log_uniform(double low, double high) {
  return std::exp(uniform(std::log(low), std::log(high)));
}

}  // namespace ctrlbench
