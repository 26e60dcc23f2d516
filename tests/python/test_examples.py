"""The Python examples run, and the prototype-to-plugin path holds: the super-twisting law in
Python (examples/python/prototype_controller.py) computes the run of the C++ plugin built from
examples/super_twisting/."""

import importlib.util
import os
import pathlib
import subprocess
import sys

import numpy as np

import ctrlbench
from conftest import SOURCE_DIR

EXAMPLES = SOURCE_DIR / "examples" / "python"


def load_example(name):
    spec = importlib.util.spec_from_file_location(name, EXAMPLES / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_python_prototype_matches_the_cpp_plugin():
    prototype = load_example("prototype_controller")
    assert ctrlbench.load_plugin(os.environ["CTRLBENCH_SUPER_TWISTING_PLUGIN"]) == \
        ["super-twisting"]
    # The same parameters, declared twice (in Python and in C++), describe alike.
    python_parameters = ctrlbench.describe("py-super-twisting")["parameters"]
    plugin_parameters = ctrlbench.describe("super-twisting")["parameters"]
    assert python_parameters == plugin_parameters
    suite = prototype.suite(["py-super-twisting", "super-twisting"])
    suite["defaults"]["horizon"] = 3
    report = ctrlbench.run(suite)
    python, plugin = report["py-super-twisting"], report["super-twisting"]
    assert python.status == plugin.status == "ok"
    # The two differ only in rounding (numpy's sqrt against exp(0.5 log) in C++, M a + C dq + G
    # summed in another order).
    np.testing.assert_allclose(python.q, plugin.q, rtol=0, atol=1e-9)
    np.testing.assert_allclose(python.u, plugin.u, rtol=0, atol=1e-9)
    np.testing.assert_allclose(python.states, plugin.states, rtol=0, atol=1e-9)
    assert python.metrics["settling_time"][0]["max"] == plugin.metrics["settling_time"][0]["max"]


def test_compare_example_writes_its_figure(tmp_path):
    figure = tmp_path / "compare.png"
    out = subprocess.run([sys.executable, str(EXAMPLES / "compare.py"), "--out", str(figure)],
                         check=True, capture_output=True, text=True).stdout
    assert figure.stat().st_size > 10000
    lines = out.splitlines()
    assert lines[0].split()[0] == "controller"
    # One table row per built-in controller of the compare suite.
    rows = [line.split()[0] for line in lines[1:] if not line.startswith("figure:")]
    assert "aptbc" in rows and "pd" in rows and len(rows) == 10
