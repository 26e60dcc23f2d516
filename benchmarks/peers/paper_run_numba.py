"""The paper run ic-1.0 compiled with Numba (Debian python3-numba): the scalar law of
paper_run_law.py under numba.njit, and the RK4 loop with preallocated stage and log arrays, as a
performance-minded Python user writes it. run() returns (q at the horizon, the q log at 1 ms)."""
import numba
import numpy as np

import paper_run_law as law

for _name in ("sig", "fuzzy_squared_norm", "arm_terms", "rhs"):
    setattr(law, _name, numba.njit(getattr(law, _name)))


@numba.njit
def _integrate(steps, dt, log_every):
    x = np.array([law.Q0[0], law.Q0[1], law.DQ0[0], law.DQ0[1], 0.0, 0.0])
    k1, k2, k3, k4, xs = np.empty(6), np.empty(6), np.empty(6), np.empty(6), np.empty(6)
    log = np.empty((steps // log_every + 1, 2))
    log[0, 0], log[0, 1] = x[0], x[1]
    for k in range(steps):
        t = k * dt
        law.rhs(t, x, k1)
        for i in range(6):
            xs[i] = x[i] + 0.5 * dt * k1[i]
        law.rhs(t + 0.5 * dt, xs, k2)
        for i in range(6):
            xs[i] = x[i] + 0.5 * dt * k2[i]
        law.rhs(t + 0.5 * dt, xs, k3)
        for i in range(6):
            xs[i] = x[i] + dt * k3[i]
        law.rhs(t + dt, xs, k4)
        for i in range(6):
            x[i] += dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i])
        if (k + 1) % log_every == 0:
            row = (k + 1) // log_every
            log[row, 0], log[row, 1] = x[0], x[1]
    return x[:2].copy(), log


def run(horizon=law.HORIZON, dt=law.DT):
    return _integrate(int(round(horizon / dt)), dt, 10)


def compile_now():
    """Compiles on a short horizon, so a timing measures the run and not the JIT."""
    run(horizon=10 * law.DT)
