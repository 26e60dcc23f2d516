#!/usr/bin/env python3
"""Optima of the tuning battery (tests/data/tuning_battery.json), computed without ctrlbench.

Every problem of the battery tunes computed torque on an exact model of the two-link arm (the
nominal model is the true one, no disturbance, a set point at q = 0, continuous control). The
closed loop is then the linear error equation e'' + kd e' + kp e = 0 on every joint, whose
solution from e(0) = -q(0), e'(0) = -dq(0) is written out below (under-, critically and
over-damped), and the torque is the arm's inverse dynamics along q = -e:
    u = M(q) q'' + C(q, dq) dq + G(q)
with the two-link arm's closed forms (m11 ... g2 as in the paper's Section 4). The metrics follow
their documented definitions on the logged samples (t_k = k dt, the trapezoid rule):
    itae = int t (|e_1| + |e_2|) dt,  torque_energy = int u^T u dt,  peak_torque = max |u_i|.
Each problem is minimised over its box in the tuner's coordinates (log of each gain) by a dense
grid and then grids zoomed around the best feasible point, each window half as wide as the one
before, down to cells of 1e-9 of the box; where a bound binds on two gains, also along the curve
on which it binds (Problem.minimise_on_bound), and the better of the two is the optimum. The
result (gains, objective, budget value, whether the bound binds) is written as JSON; the battery
test (tests/tuning/test_tuning_battery.cpp) and benchmarks/tuning_battery.py compare the tuner
against it.

Usage: known_optima.py SUITE [OUT]   (NumPy only; writes OUT, or prints to standard output)
"""
import json
import sys

import numpy as np


def error_response(kp, kd, e0, v0, t):
    """e, e' and e'' of e'' + kd e' + kp e = 0 from (e0, v0), for arrays of gains (one row each)."""
    kp = np.asarray(kp, float)[:, None]
    kd = np.asarray(kd, float)[:, None]
    sigma = kd / 2
    disc = sigma * sigma - kp
    # Under-damped: e = exp(-sigma t) (e0 cos wt + (v0 + sigma e0) / w sin wt).
    w = np.sqrt(np.maximum(-disc, 1e-300))
    decay = np.exp(-sigma * t)
    cos, sin = np.cos(w * t), np.sin(w * t)
    b = (v0 + sigma * e0) / w
    e_under = decay * (e0 * cos + b * sin)
    v_under = decay * (-sigma * (e0 * cos + b * sin) + w * (b * cos - e0 * sin))
    # Over-damped: two real roots r1 > r2; critically damped: e = (e0 + (v0 + sigma e0) t) e^-st.
    root = np.sqrt(np.maximum(disc, 0.0))
    r1, r2 = -sigma + root, -sigma - root
    split = np.where(root > 0, r1 - r2, 1.0)
    a1, a2 = (v0 - r2 * e0) / split, -(v0 - r1 * e0) / split
    x1, x2 = np.exp(r1 * t), np.exp(r2 * t)
    e_over = a1 * x1 + a2 * x2
    v_over = a1 * r1 * x1 + a2 * r2 * x2
    c = v0 + sigma * e0
    e_crit = (e0 + c * t) * decay
    v_crit = (c - sigma * (e0 + c * t)) * decay
    under = disc < 0
    critical = disc == 0
    e = np.where(under, e_under, np.where(critical, e_crit, e_over))
    v = np.where(under, v_under, np.where(critical, v_crit, v_over))
    return e, v, -kd * v - kp * e


def arm_torque(arm, q, dq, ddq):
    """The two-link arm's inverse dynamics, joint by joint (arrays of any shape)."""
    m1, m2, l1, l2 = arm["m1"], arm["m2"], arm["l1"], arm["l2"]
    j1, j2, g = arm["J1"], arm["J2"], arm["gravity"]
    c2, s2 = np.cos(q[1]), np.sin(q[1])
    m11 = (m1 + m2) * l1**2 + m2 * l2**2 + 2 * m2 * l1 * l2 * c2 + j1
    m12 = m2 * l2**2 + m2 * l1 * l2 * c2
    m22 = m2 * l2**2 + j2
    h = m2 * l1 * l2 * s2
    c12 = np.cos(q[0] + q[1])
    g1 = (m1 + m2) * l1 * g * np.cos(q[0]) + m2 * l2 * g * c12
    g2 = m2 * l2 * g * c12
    u1 = m11 * ddq[0] + m12 * ddq[1] - h * dq[1] * dq[0] - h * (dq[0] + dq[1]) * dq[1] + g1
    u2 = m12 * ddq[0] + m22 * ddq[1] + h * dq[0] * dq[0] + g2
    return u1, u2


def trapezoid(y, dt):
    return dt * (y.sum(-1) - 0.5 * (y[..., 0] + y[..., -1]))


class Problem:
    """One section of the battery: its arm, cases, free gains, objective and budget."""

    def __init__(self, suite, section, arm, cases, horizon, dt):
        self.id = section["id"]
        self.arm, self.cases, self.dt = arm, cases, dt
        self.t = np.arange(int(round(horizon / dt)) + 1) * dt
        self.free = section["controllers"]["computed-torque"]
        self.weights = {term["metric"]: term.get("weight", 1.0) for term in
                        (section["objective"] if isinstance(section["objective"], list)
                         else [section["objective"]])}
        budget = section.get("budget", [])
        self.bounds = []
        if budget:
            at_most = budget[0]["at_most"]
            self.bounds = at_most if isinstance(at_most, list) else [at_most]
        self.low = np.log([p["low"] for p in self.free])
        self.high = np.log([p["high"] for p in self.free])

    def gains(self, x):
        """Unit-box points (rows) to the gains kp_j, kd_j of both joints."""
        values = np.exp(self.low + x * (self.high - self.low))
        held = getattr(self, "held", {"kp": 0.0, "kd": 0.0})
        kp, kd = np.full((len(x), 2), held["kp"]), np.full((len(x), 2), held["kd"])
        for i, p in enumerate(self.free):
            target = kp if p["name"].startswith("kp") else kd
            if "[" in p["name"]:
                target[:, int(p["name"][3:-1])] = values[:, i]
            else:
                target[:, :] = values[:, i:i + 1]
        return kp, kd

    def evaluate(self, x):
        """Objective and peak torque (max over joints and cases) at unit-box points x."""
        kp, kd = self.gains(x)
        itae = np.zeros(len(x))
        energy = np.zeros(len(x))
        peak = np.zeros(len(x))
        for q0, dq0 in self.cases:
            e, v, a = zip(*(error_response(kp[:, j], kd[:, j], -q0[j], -dq0[j], self.t)
                            for j in range(2)))
            q = [-e[0], -e[1]]
            dq = [-v[0], -v[1]]
            ddq = [-a[0], -a[1]]
            u = arm_torque(self.arm, q, dq, ddq)
            itae += trapezoid(self.t * (np.abs(e[0]) + np.abs(e[1])), self.dt) / len(self.cases)
            energy += trapezoid(u[0] ** 2 + u[1] ** 2, self.dt) / len(self.cases)
            peak = np.maximum(peak, np.maximum(np.abs(u[0]).max(-1), np.abs(u[1]).max(-1)))
        objective = self.weights.get("itae", 0.0) * itae + \
            self.weights.get("torque_energy", 0.0) * energy
        return objective, peak

    def evaluate_chunked(self, x, chunk=256):
        parts = [self.evaluate(x[i:i + chunk]) for i in range(0, len(x), chunk)]
        return np.concatenate([p[0] for p in parts]), np.concatenate([p[1] for p in parts])

    def minimise(self, bound):
        """The best feasible point of the box by a dense grid, then zoomed grids around it."""
        n = len(self.free)
        points = {1: 4001, 2: 161, 3: 31, 4: 17}[n] if n in (1, 2, 3, 4) else 9
        lo, hi = np.zeros(n), np.ones(n)
        best_x, best_j = None, np.inf
        while True:
            axes = [np.linspace(lo[i], hi[i], points) for i in range(n)]
            x = np.stack(np.meshgrid(*axes, indexing="ij"), -1).reshape(-1, n)
            objective, peak = self.evaluate_chunked(x)
            feasible = peak <= bound if bound is not None else np.ones(len(x), bool)
            if not feasible.any():
                raise RuntimeError(f"{self.id}: no feasible grid point at bound {bound}")
            objective = np.where(feasible, objective, np.inf)
            k = int(np.argmin(objective))
            if objective[k] < best_j:
                best_j, best_x = objective[k], x[k]
            cell = (hi - lo) / (points - 1)
            if cell.max() < 1e-9:
                break
            # The next window is half as wide, centred on the best point: slow enough to follow
            # a bound that binds along a curve (a window of a few cells stalls on it).
            half = (hi - lo) / 4
            lo = np.maximum(0.0, best_x - half)
            hi = np.minimum(1.0, best_x + half)
            points = {1: 41, 2: 21, 3: 11, 4: 7}.get(n, 5)
        if bound is not None and n == 2:
            on_bound = self.minimise_on_bound(bound)
            if on_bound is not None and on_bound[1] < best_j:
                best_x, best_j = on_bound
        return self.result(best_x, bound)

    def minimise_on_bound(self, bound):
        """The best point where the bound binds, for kp and kd: at each kd, the largest kp the
        bound admits (by bisection: the torque grows with kp from the cases' initial states,
        whose e(0) and e'(0) share their signs joint by joint), then the objective along that
        curve minimised over kd by a grid and windows halved around its best point."""
        kp = next(i for i, p in enumerate(self.free) if p["name"] == "kp")
        kd = 1 - kp

        def curve(xd):
            lo, hi = np.zeros(len(xd)), np.ones(len(xd))
            x = np.zeros((len(xd), 2))
            x[:, kd] = xd
            for _ in range(40):
                x[:, kp] = (lo + hi) / 2
                feasible = self.evaluate_chunked(x)[1] <= bound
                lo, hi = np.where(feasible, x[:, kp], lo), np.where(feasible, hi, x[:, kp])
            x[:, kp] = lo
            objective, peak = self.evaluate_chunked(x)
            return x, np.where(peak <= bound, objective, np.inf)

        lo, hi, points = 0.0, 1.0, 201
        best_x, best_j = None, np.inf
        while hi - lo > 1e-9:
            x, objective = curve(np.linspace(lo, hi, points))
            k = int(np.argmin(objective))
            if objective[k] < best_j:
                best_x, best_j = x[k], objective[k]
            half = (hi - lo) / 4
            lo, hi, points = max(0.0, best_x[kd] - half), min(1.0, best_x[kd] + half), 11
        return None if best_x is None else (best_x, best_j)

    def result(self, best_x, bound):
        objective, peak = self.evaluate(best_x[None, :])
        values = np.exp(self.low + best_x * (self.high - self.low))
        result = {"free": {p["name"]: float(v) for p, v in zip(self.free, values)},
                  "objective": float(objective[0])}
        if bound is not None:
            result.update({"at_most": bound, "peak_torque": float(peak[0]),
                           "binding": bool(peak[0] > bound * (1 - 1e-6))})
        return result


def separable(problem):
    """A problem of per-joint gains on an arm whose joints do not interact (the battery's
    decoupled arm: its coupling terms are 1e-9 of its inertias): each joint's share of the
    objective depends on its own gains only, so each joint is minimised with the other's gains
    held, and the optimum is the two together."""
    free = {}
    for joint in range(2):
        sub = Problem.__new__(Problem)
        sub.__dict__.update(problem.__dict__)
        sub.free = [p for p in problem.free if p["name"].endswith(f"[{joint}]")]
        sub.low = np.log([p["low"] for p in sub.free])
        sub.high = np.log([p["high"] for p in sub.free])
        sub.held = {"kp": 10.0, "kd": 5.0}  # the other joint's gains, any stable pair
        free.update(sub.minimise(None)["free"])
    x = (np.log([[free[p["name"]] for p in problem.free]]) - problem.low) / \
        (problem.high - problem.low)
    objective, _ = problem.evaluate(x)
    return {"free": free, "objective": float(objective[0])}


def main():
    suite_path = sys.argv[1]
    with open(suite_path) as f:
        suite = json.load(f)
    defaults = suite["defaults"]
    horizon, dt = defaults["horizon"], defaults["log_period"]
    sweeps = {s["id"]: s for s in suite["sweeps"]}
    out = {"suite": suite["name"], "problems": []}
    for section in suite["tuning"]:
        training = sweeps[section["training"]]
        arm = dict(defaults["plant"]["true"])
        arm.update(training.get("run", {}).get("plant", {}).get("true", {}))
        states = next(a for a in training["grid"] if a["path"] == "initial_state")["values"]
        cases = [(np.array(s["q"], float), np.array(s["dq"], float)) for s in states]
        problem = Problem(suite, section, arm, cases, horizon, dt)
        entry = {"id": section["id"], "points": []}
        if problem.bounds:
            for bound in problem.bounds:
                entry["points"].append(problem.minimise(bound))
        elif all("[" in p["name"] for p in problem.free):
            entry["points"].append(separable(problem))
        else:
            entry["points"].append(problem.minimise(None))
        out["problems"].append(entry)
    text = json.dumps(out, indent=1) + "\n"
    if len(sys.argv) > 2:
        with open(sys.argv[2], "w") as f:
            f.write(text)
    else:
        sys.stdout.write(text)


if __name__ == "__main__":
    main()
