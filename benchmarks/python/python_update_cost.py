#!/usr/bin/env python3
"""What a controller written in Python costs per update, beside the same law built in.

A PD with gravity compensation written in Python (the one of docs/python.md) and the built-in
`pd`, on the paper's scenario: each update timed by `Run.timing()` (the run's states replayed,
docs/timing.md), and the wall time of the whole 10 s run (400 000 updates under RK4 at 1e-4 s).

    PYTHONPATH=build/python python3 benchmarks/python/python_update_cost.py
"""

import time

import numpy as np

import ctrlbench


@ctrlbench.register
class PythonPd(ctrlbench.Controller):
    """PD with gravity compensation, in Python."""

    name = "python-pd"
    parameters = [ctrlbench.Parameter.joint_vector("kp", 60.0, greater_than=0),
                  ctrlbench.Parameter.joint_vector("kd", 30.0, greater_than=0)]

    def configure(self, params, model):
        self.kp, self.kd, self.model = np.array(params["kp"]), np.array(params["kd"]), model

    def compute(self, t, q, dq, reference, state):
        return self.model.gravity(q) - (self.kp * (q - reference.qd)
                                        + self.kd * (dq - reference.dqd))


def main():
    rows = []
    for name in ("pd", "python-pd"):
        start = time.perf_counter()
        run = ctrlbench.simulate(name, horizon=10)
        wall = time.perf_counter() - start
        timing = run.timing(passes=5)
        rows.append((name, timing["median_ns"], timing["p99_ns"], wall,
                     run.entry["statistics"]["rhs_evaluations"]))
    print(f"{'controller':<10} {'median':>10} {'p99':>10} {'10 s run':>10} {'updates':>9}")
    for name, median, p99, wall, updates in rows:
        print(f"{name:<10} {median / 1000:8.2f} us {p99 / 1000:8.2f} us {wall:8.2f} s {updates:9d}")
    print(f"python-pd / pd: {rows[1][1] / rows[0][1]:.0f}x per update, "
          f"{rows[1][3] / rows[0][3]:.1f}x per run")


if __name__ == "__main__":
    main()
