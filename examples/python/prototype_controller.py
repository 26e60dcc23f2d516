#!/usr/bin/env python3
"""A controller idea tried in Python before writing C++: the super-twisting sliding-mode law,
registered by name and run next to APTBC on the paper's scenario.

    PYTHONPATH=build/python python3 examples/python/prototype_controller.py [--plugin SO]

Its parameters are those of the C++ plugin examples/super_twisting/ (docs/plugins.md). With
--plugin naming that plugin built (build/tests/plugins/test_super_twisting.so, or your own
build of the example), the same suite runs the C++ law too and the two are compared: the path
from a prototype to a plugin that docs/python.md follows.
"""

import argparse

import numpy as np

import ctrlbench


@ctrlbench.register
class PySuperTwisting(ctrlbench.Controller):
    """Super-twisting second-order sliding mode (Levant 1993), in Python."""

    name = "py-super-twisting"
    parameters = [
        ctrlbench.Parameter.joint_vector("lambda", 5.0, greater_than=0, unit="1/s",
                                         description="surface slope Lambda"),
        ctrlbench.Parameter.joint_vector("k1", 4.0, greater_than=0, unit="rad^(1/2)/s^(3/2)",
                                         description="gain of the sig^(1/2)(s) term"),
        ctrlbench.Parameter.joint_vector("k2", 4.0, greater_than=0, unit="rad/s^3",
                                         description="gain of the integrated sign(s) term"),
        ctrlbench.Parameter.number("phi", 1e-3, greater_than=0, unit="rad/s",
                                   description="width of sat(s / phi), the smoothed sign"),
    ]

    def configure(self, params, model):
        self.lam = np.array(params["lambda"])
        self.k1 = np.array(params["k1"])
        self.k2 = np.array(params["k2"])
        self.phi = params["phi"]
        self.model = model
        # w, the integral of -k2 sat(s / phi), one per joint.
        self.state_names = [f"w{i + 1}" for i in range(model.dof)]

    def compute(self, t, q, dq, reference, w):
        # s = de + Lambda e; a = ddqd - Lambda de - k1 sig^(1/2)(s) + w, dw/dt = -k2 sat(s/phi);
        # u = M(q) a + C(q, dq) dq + G(q) on the nominal model.
        e, de = q - reference.qd, dq - reference.dqd
        s = de + self.lam * e
        a = reference.ddqd - self.lam * de - self.k1 * np.sign(s) * np.sqrt(np.abs(s)) + w
        u = (self.model.mass_matrix(q) @ a + self.model.coriolis_product(q, dq, dq)
             + self.model.gravity(q))
        return u, -self.k2 * np.clip(s / self.phi, -1.0, 1.0)


def suite(controllers):
    """The paper's scenario (its arm, disturbance and reference are the defaults), one run per
    controller type, from the paper's initial state."""
    return {
        "name": "prototype",
        "defaults": {"horizon": 10, "initial_state": {"q": [1.0, 1.0], "dq": [0.1, 0.1]},
                     "metrics": {"settling_bands": [0.01]}},
        "runs": [{"id": name, "controller": {"type": name}} for name in controllers],
    }


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--plugin", help="the C++ super-twisting plugin, to compare with")
    arguments = parser.parse_args()
    names = ["aptbc", "py-super-twisting"]
    if arguments.plugin:
        names += ctrlbench.load_plugin(arguments.plugin)
    report = ctrlbench.run(suite(names))
    print(report.table(rows="runs").to_string(index=False))
    timing = report["py-super-twisting"].timing(passes=3)
    print(f"one update of the Python prototype: {timing['median_ns'] / 1000:.1f} us median; "
          f"{timing['verdict']}")
    if arguments.plugin:
        python, plugin = report["py-super-twisting"], report["super-twisting"]
        print(f"Python prototype against the C++ plugin: max |q difference| "
              f"{np.abs(python.q - plugin.q).max():.3g} rad, max |u difference| "
              f"{np.abs(python.u - plugin.u).max():.3g} N m")


if __name__ == "__main__":
    main()
