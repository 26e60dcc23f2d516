"""The paper run ic-1.0 in NumPy: the law of paper_run_law.py written over arrays of one entry
per joint (np.abs, np.sign, np.tanh, a 2x2 solve), RK4 over a state array, as a NumPy user writes
it. run() returns (q at the horizon, the q log at 1 ms)."""
import numpy as np

import paper_run_law as law

_CENTRES = np.array(law.CENTRES)


def _sig(x, a):
    return np.sign(x) * np.abs(x) ** a


def _arm(m1, m2, q, dq):
    c2, s2 = np.cos(q[1]), np.sin(q[1])
    c1, c12 = np.cos(q[0]), np.cos(q[0] + q[1])
    mass = np.array([
        [(m1 + m2) * law.L1**2 + m2 * law.L2**2 + 2.0 * m2 * law.L1 * law.L2 * c2 + law.J1,
         m2 * law.L2**2 + m2 * law.L1 * law.L2 * c2],
        [m2 * law.L2**2 + m2 * law.L1 * law.L2 * c2, m2 * law.L2**2 + law.J2]])
    h = m2 * law.L1 * law.L2 * s2
    coriolis = np.array([[-h * dq[1], -h * (dq[0] + dq[1])], [h * dq[0], 0.0]])
    gravity = np.array([(m1 + m2) * law.L1 * law.GRAV * c1 + m2 * law.L2 * law.GRAV * c12,
                        m2 * law.L2 * law.GRAV * c12])
    return mass, coriolis @ dq + gravity


def _rhs(t, x):
    q, dq, theta, dl = x[0:2], x[2:4], x[4], x[5]
    g = law.GAMMA
    e1t, e4t = np.exp(-t), np.exp(-4.0 * t)
    qd = np.array([1.25 - 1.4 * e1t + 0.35 * e4t, 1.25 + e1t - 0.25 * e4t])
    dqd = np.array([1.4 * e1t - 1.4 * e4t, -e1t + e4t])
    ddqd = np.array([-1.4 * e1t + 5.6 * e4t, e1t - 4.0 * e4t])
    e = q - qd
    abar = law.K1 * _sig(e, 1.0 - g) + law.K2 * _sig(e, 1.0 + g) + law.K3 * e
    z = dq - dqd + abar * np.tanh(e * abar / law.VARPI)
    weighted_sum = q.sum() + dq.sum() + e.sum()
    exponents = (2.0 * weighted_sum * _CENTRES - 3.0 * law.DOF * _CENTRES**2) / (2.0 * law.SIGMA**2)
    strengths = np.exp(exponents - exponents.max())
    basis = strengths / strengths.sum()
    s_norm2 = basis @ basis
    theta_c, dl_c = max(theta, 0.0), max(dl, 0.0)
    adaptive = (theta_c * s_norm2 + dl_c) * law.INV_2TAU2
    a = ddqd - law.K1 * _sig(z, 1.0 - g) - law.K2 * _sig(z, 1.0 + g) - (law.H3 + adaptive) * z
    nominal_mass, nominal_bias = _arm(law.NOMINAL_M1, law.NOMINAL_M2, q, dq)
    u = nominal_mass @ a + nominal_bias
    disturbance = np.array([0.5 * np.sin(200.0 * np.pi * t) + 0.2 * np.sin(t),
                            0.5 * np.sin(200.0 * np.pi * t) + 0.2 * np.cos(2.0 * t)])
    mass, bias = _arm(law.TRUE_M1, law.TRUE_M2, q, dq)
    ddq = np.linalg.solve(mass, u + disturbance - bias)
    z_norm2 = z @ z
    d_theta = (law.LAMBDA * s_norm2 * z_norm2 * law.INV_2TAU2 - law.M_GAIN * theta
               - law.C1 * theta_c ** (1.0 + g))
    d_dl = z_norm2 * law.INV_2TAU2 - law.M_GAIN * dl - law.C2 * dl_c ** (1.0 + g)
    return np.concatenate([dq, ddq, [d_theta, d_dl]])


def run(horizon=law.HORIZON, dt=law.DT):
    steps = int(round(horizon / dt))
    x = np.array([*law.Q0, *law.DQ0, 0.0, 0.0])
    log = np.empty((steps // 10 + 1, 2))
    log[0] = x[:2]
    for k in range(steps):
        t = k * dt
        k1 = _rhs(t, x)
        k2 = _rhs(t + 0.5 * dt, x + 0.5 * dt * k1)
        k3 = _rhs(t + 0.5 * dt, x + 0.5 * dt * k2)
        k4 = _rhs(t + dt, x + dt * k3)
        x = x + dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4)
        if (k + 1) % 10 == 0:
            log[(k + 1) // 10] = x[:2]
    return x[:2].copy(), log
