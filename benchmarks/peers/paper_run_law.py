"""The paper run ic-1.0 (APTBC on the two-link arm, Section 4 of the paper) written once, as plain
scalar Python, for the peers of ctrlbench: paper_run_numba.py compiles these functions with
numba.njit, paper_run_numpy.py writes the same law over NumPy arrays.

Everything here restates docs/aptbc.md independently of ctrlbench's C++ sources:
  e = q - qd, de = dq - dqd, sig^a(x) = |x|^a sign(x)
  (16) abar = k1 sig^(1-g)(e) + k2 sig^(1+g)(e) + k3 e,  (15) alpha = -abar tanh(e abar / varpi)
  z = de - alpha
  (26) u = M0 a + C0 dq + G0,  a = ddqd - h1 sig^(1-g)(z) - h2 sig^(1+g)(z)
                                    - (h3 + (theta S^T S + dl) / (2 tau^2)) z
  (27) theta' = lambda S^T S |z|^2 / (2 tau^2) - m1 theta - c1 theta^(1+g)
  (28) dl'    = |z|^2 / (2 tau^2) - m2 dl - c2 dl^(1+g)
with the estimates clamped at 0 before use, the fuzzy basis of five Gaussian rules (centres
-2..2, sigma 1) on X = [q; dq; e], the paper's reference and 100 Hz disturbance, and classical
RK4 at dt = 1e-4 s over 10 s.
"""
import math

# Design parameters of the run (benchmarks/suites/paper.json, run ic-1.0).
TS, B, GAMMA, BETA1, BETA2, KAPPA = 5.0, 1.5, 5.0 / 13.0, 1.0, 1.0, 0.4
TAU, LAMBDA, VARPI, K3, H3 = 2.0, 1.0, 1e-5, 0.5, 0.5
DOF = 2
CENTRES = (-2.0, -1.0, 0.0, 1.0, 2.0)
SIGMA = 1.0
# The two-link arm: lengths, rotor inertias, gravity; true and nominal masses.
L1, L2, J1, J2, GRAV = 1.0, 0.8, 5.0, 5.0, 9.8
TRUE_M1, TRUE_M2 = 1.2, 0.4
NOMINAL_M1, NOMINAL_M2 = 1.5, 0.5
Q0 = (1.0, 1.0)
DQ0 = (0.1, 0.1)
HORIZON, DT = 10.0, 1e-4


def gains():
    """(16), (26)-(28): k1 = h1, k2 = h2, m1 = m2, c1, c2."""
    g = GAMMA
    kbar1 = B * math.pi / (KAPPA * g * TS) * math.sqrt(BETA1 / BETA2)
    k1 = kbar1 * 0.5 ** (1.0 - g / 2.0)
    b_coefficient = B * math.pi * KAPPA / (g * TS) * math.sqrt(BETA2 / BETA1)
    kbar2 = (DOF ** (g / 2.0)) * (2.0 ** (g / 2.0)) * (3.0 ** (g / 2.0)) * b_coefficient
    k2 = kbar2 * 0.5 ** (1.0 + g / 2.0)
    m = kbar1 ** (2.0 / (2.0 - g))
    c_common = (3.0 ** (g / 2.0) * math.pi * B * KAPPA * (2.0 + g)
                / (g * TS * 2.0 ** (1.0 + g / 2.0) * (1.0 + g)) * math.sqrt(BETA1 / BETA2))
    return k1, k2, m, c_common / LAMBDA ** (g / 2.0), c_common


K1, K2, M_GAIN, C1, C2 = gains()
INV_2TAU2 = 1.0 / (2.0 * TAU * TAU)


def sig(x, a):
    if x == 0.0:
        return 0.0
    return math.copysign(abs(x) ** a, x)


def fuzzy_squared_norm(weighted_sum, inputs):
    """S^T S of the normalised Gaussian basis, S_l = softmax_l((2 c_l B - N c_l^2) / (2 sigma^2))."""
    k = 1.0 / (2.0 * SIGMA * SIGMA)
    largest = -1e300
    for c in CENTRES:
        largest = max(largest, (2.0 * weighted_sum * c - inputs * c * c) * k)
    total = 0.0
    squares = 0.0
    for c in CENTRES:
        s = math.exp((2.0 * weighted_sum * c - inputs * c * c) * k - largest)
        total += s
        squares += s * s
    return squares / (total * total)


def arm_terms(m1, m2, q1, q2, dq1, dq2):
    """Mass matrix entries and C dq + G of the arm."""
    c1, s2, c2 = math.cos(q1), math.sin(q2), math.cos(q2)
    c12 = math.cos(q1 + q2)
    m11 = (m1 + m2) * L1 * L1 + m2 * L2 * L2 + 2.0 * m2 * L1 * L2 * c2 + J1
    m12 = m2 * L2 * L2 + m2 * L1 * L2 * c2
    m22 = m2 * L2 * L2 + J2
    h = m2 * L1 * L2 * s2
    g12 = m2 * L2 * GRAV * c12
    bias1 = -h * dq2 * dq1 - h * (dq1 + dq2) * dq2 + (m1 + m2) * L1 * GRAV * c1 + g12
    bias2 = h * dq1 * dq1 + g12
    return m11, m12, m22, bias1, bias2


def rhs(t, x, dx):
    """The closed loop x = [q1, q2, dq1, dq2, theta_hat, dl_hat] -> dx."""
    q1, q2, dq1, dq2, theta, dl = x[0], x[1], x[2], x[3], x[4], x[5]
    e1t, e4t = math.exp(-t), math.exp(-4.0 * t)
    qd1, qd2 = 1.25 - 1.4 * e1t + 0.35 * e4t, 1.25 + e1t - 0.25 * e4t
    dqd1, dqd2 = 1.4 * e1t - 1.4 * e4t, -e1t + e4t
    ddqd1, ddqd2 = -1.4 * e1t + 5.6 * e4t, e1t - 4.0 * e4t
    g = GAMMA
    e1, e2 = q1 - qd1, q2 - qd2
    abar1 = K1 * sig(e1, 1.0 - g) + K2 * sig(e1, 1.0 + g) + K3 * e1
    abar2 = K1 * sig(e2, 1.0 - g) + K2 * sig(e2, 1.0 + g) + K3 * e2
    z1 = dq1 - dqd1 + abar1 * math.tanh(e1 * abar1 / VARPI)
    z2 = dq2 - dqd2 + abar2 * math.tanh(e2 * abar2 / VARPI)
    s_norm2 = fuzzy_squared_norm(q1 + q2 + dq1 + dq2 + e1 + e2, 3.0 * DOF)
    theta_c, dl_c = max(theta, 0.0), max(dl, 0.0)
    adaptive = (theta_c * s_norm2 + dl_c) * INV_2TAU2
    a1 = ddqd1 - K1 * sig(z1, 1.0 - g) - K2 * sig(z1, 1.0 + g) - (H3 + adaptive) * z1
    a2 = ddqd2 - K1 * sig(z2, 1.0 - g) - K2 * sig(z2, 1.0 + g) - (H3 + adaptive) * z2
    n11, n12, n22, nb1, nb2 = arm_terms(NOMINAL_M1, NOMINAL_M2, q1, q2, dq1, dq2)
    u1 = n11 * a1 + n12 * a2 + nb1
    u2 = n12 * a1 + n22 * a2 + nb2
    z_norm2 = z1 * z1 + z2 * z2
    dx[4] = LAMBDA * s_norm2 * z_norm2 * INV_2TAU2 - M_GAIN * theta - C1 * theta_c ** (1.0 + g)
    dx[5] = z_norm2 * INV_2TAU2 - M_GAIN * dl - C2 * dl_c ** (1.0 + g)
    wave = 0.5 * math.sin(200.0 * math.pi * t)
    tau1 = u1 + wave + 0.2 * math.sin(t)
    tau2 = u2 + wave + 0.2 * math.cos(2.0 * t)
    m11, m12, m22, b1, b2 = arm_terms(TRUE_M1, TRUE_M2, q1, q2, dq1, dq2)
    r1, r2 = tau1 - b1, tau2 - b2
    det = m11 * m22 - m12 * m12
    dx[0] = dq1
    dx[1] = dq2
    dx[2] = (m22 * r1 - m12 * r2) / det
    dx[3] = (m11 * r2 - m12 * r1) / det
