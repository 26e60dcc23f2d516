// The free response of e'' + 2 zeta omega e' + omega^2 e = 0 from e(0) = 1, e'(0) = 0 in closed
// form, e(t) = exp(-zeta omega t) (cos(wd t) + zeta / sqrt(1 - zeta^2) sin(wd t)) with
// wd = omega sqrt(1 - zeta^2): what computed torque on an exact model makes of every joint's
// error, so that the tuner's optima can be computed without a simulation.
#pragma once

namespace ctrlbench::test {

/// ITAE of the unit free response over [0, horizon], underdamped, by composite Simpson.
double unit_itae(double zeta, double omega, double horizon);

/// The ITAE-optimal damping ratio at `omega`, by golden-section search on [0.3, 0.95].
double optimal_damping(double omega, double horizon);

/// max over t in [0, horizon] of |e''(t)| / omega^2 for the unit response, on a fine grid: the
/// peak torque of computed torque on a constant inertia I is I omega^2 |e0| times this.
double unit_peak_acceleration(double zeta, double omega, double horizon);

}  // namespace ctrlbench::test
