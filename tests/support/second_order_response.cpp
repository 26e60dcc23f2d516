#include "support/second_order_response.hpp"

#include <algorithm>
#include <cmath>

namespace ctrlbench::test {

double unit_itae(double zeta, double omega, double horizon) {
  const double wd = omega * std::sqrt(1.0 - zeta * zeta);
  const double ratio = zeta / std::sqrt(1.0 - zeta * zeta);
  const auto integrand = [&](double t) {
    return t *
           std::abs(std::exp(-zeta * omega * t) * (std::cos(wd * t) + ratio * std::sin(wd * t)));
  };
  const int intervals = 200000;
  const double h = horizon / intervals;
  double sum = integrand(0.0) + integrand(horizon);
  for (int k = 1; k < intervals; ++k) sum += (k % 2 == 1 ? 4.0 : 2.0) * integrand(k * h);
  return sum * h / 3.0;
}

double optimal_damping(double omega, double horizon) {
  const double golden = (std::sqrt(5.0) - 1.0) / 2.0;
  double a = 0.3, b = 0.95;
  while (b - a > 1e-7) {
    const double c = b - golden * (b - a), d = a + golden * (b - a);
    if (unit_itae(c, omega, horizon) < unit_itae(d, omega, horizon)) {
      b = d;
    } else {
      a = c;
    }
  }
  return 0.5 * (a + b);
}

double unit_peak_acceleration(double zeta, double omega, double horizon) {
  // e'' / omega^2 = -exp(-zeta omega t) (cos(wd t) - zeta / sqrt(1 - zeta^2) sin(wd t)),
  // from e'' = -2 zeta omega e' - omega^2 e and e' = -omega / sqrt(1 - zeta^2) exp(..) sin(wd t).
  const double wd = omega * std::sqrt(1.0 - zeta * zeta);
  const double ratio = zeta / std::sqrt(1.0 - zeta * zeta);
  double peak = 0.0;
  const int steps = 200000;
  for (int k = 0; k <= steps; ++k) {
    const double t = horizon * k / steps;
    peak = std::max(peak, std::abs(std::exp(-zeta * omega * t) *
                                   (std::cos(wd * t) - ratio * std::sin(wd * t))));
  }
  return peak;
}

}  // namespace ctrlbench::test
