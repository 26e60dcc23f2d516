#include "controllers/virtual_control.hpp"

#include <cmath>

namespace ctrlbench {

double virtual_control(double e, const SigPair& powers, const VirtualControlGains& g) {
  const double abar = alpha_bar(e, powers, g);
  return -abar * std::tanh(e * abar / g.varpi);  // (15)
}

VirtualControl virtual_control_with_rate(double e, double de, const SigPair& powers,
                                         const VirtualControlGains& g) {
  const double abar = alpha_bar(e, powers, g);
  const double t = std::tanh(e * abar / g.varpi);
  // e * abar' = (k1 (1-g) sig^(1-g)(e) + k2 (1+g) sig^(1+g)(e) + k3 e) de, finite at e = 0.
  const double e_abar_dot =
      (g.k1 * (1.0 - g.gamma) * powers.low + g.k2 * (1.0 + g.gamma) * powers.high + g.k3 * e) * de;
  double abar_dot_t = 0.0;  // abar' T, exactly 0 at e = 0 where T = 0
  if (e != 0.0) {
    // |e|^-g = |e|^(1-g) / |e| and |e|^g = |e|^(1+g) / |e|, from the powers already formed.
    const double abs_e = std::abs(e);
    const double abar_dot = (g.k1 * (1.0 - g.gamma) * std::abs(powers.low) / abs_e +
                             g.k2 * (1.0 + g.gamma) * std::abs(powers.high) / abs_e + g.k3) *
                            de;
    abar_dot_t = abar_dot * t;
  }
  const double alpha_dot = -abar_dot_t - abar * (1.0 - t * t) * (de * abar + e_abar_dot) / g.varpi;
  return {-abar * t, alpha_dot};
}

}  // namespace ctrlbench
