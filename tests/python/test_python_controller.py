"""A controller written in Python runs like a built-in: same numbers, same validation, and an
exception in it ends only its own run."""

import numpy as np
import pytest

import ctrlbench


class PythonPd(ctrlbench.Controller):
    """PD with gravity compensation, u = G(q) - Kp (q - qd) - Kd (dq - dqd)."""

    name = "python-pd"
    parameters = [
        ctrlbench.Parameter.joint_vector("kp", 60.0, greater_than=0, unit="N m/rad",
                                         description="proportional gain"),
        ctrlbench.Parameter.joint_vector("kd", 30.0, greater_than=0, unit="N m s/rad",
                                         description="derivative gain"),
    ]

    def configure(self, params, model):
        self.kp = np.array(params["kp"])
        self.kd = np.array(params["kd"])
        self.model = model

    def compute(self, t, q, dq, reference, state):
        return self.model.gravity(q) - (self.kp * (q - reference.qd)
                                        + self.kd * (dq - reference.dqd))


class Clock(ctrlbench.Controller):
    """Zero torque and one internal state with derivative 1: the state is t at every sample."""

    name = "python-clock"
    state_names = ["clock"]
    signal_names = ["twice_clock"]

    def initial_state(self):
        return np.array([0.0])

    def compute(self, t, q, dq, reference, state):
        return np.zeros(len(q)), np.array([1.0])

    def signals(self, t, q, dq, reference, state):
        return 2.0 * state


class FailsAtHalfSecond(PythonPd):
    name = "python-fails"

    def compute(self, t, q, dq, reference, state):
        if t >= 0.5:
            raise ZeroDivisionError("the law divided by zero")
        return super().compute(t, q, dq, reference, state)


for controller in (PythonPd, Clock, FailsAtHalfSecond):
    ctrlbench.register(controller)


def test_python_pd_matches_the_built_in_pd():
    # Both the paper's scenario (disturbance, exponential reference), gains given per joint.
    params = {"kp": [80.0, 50.0], "kd": [20.0, 10.0]}
    python = ctrlbench.simulate("python-pd", params, horizon=3)
    built_in = ctrlbench.simulate("pd", params, horizon=3)
    assert python.status == built_in.status == "ok"
    for name in ("q", "dq", "u", "u_cmd"):
        np.testing.assert_allclose(getattr(python, name), getattr(built_in, name), rtol=0,
                                   atol=1e-12, err_msg=name)
    assert python.metrics["peak_torque"]["max"] == pytest.approx(
        built_in.metrics["peak_torque"]["max"], abs=1e-12)


def test_internal_state_is_integrated_with_the_plant():
    run = ctrlbench.simulate("python-clock", horizon=1, log_period=0.01)
    # d(clock)/dt = 1 is integrated exactly by RK4: clock(t) = t at every logged sample.
    np.testing.assert_allclose(run.states[:, 0], run.t, rtol=0, atol=1e-12)
    np.testing.assert_allclose(run.signals[:, 0], 2 * run.t, rtol=0, atol=1e-12)
    assert run.state_names == ["clock"] and run.signal_names == ["twice_clock"]


def test_an_exception_makes_an_error_run_and_the_suite_goes_on():
    suite = {
        "name": "mixed",
        "defaults": {"horizon": 1, "initial_state": {"q": [1.0, 1.0], "dq": [0.1, 0.1]}},
        "runs": [
            {"id": "fails", "controller": {"type": "python-fails"}},
            {"id": "python", "controller": {"type": "python-pd"}},
            {"id": "built-in", "controller": {"type": "pd"}},
        ],
    }
    report = ctrlbench.run(suite, jobs=2)
    fails = report["fails"]
    assert fails.status == "error"
    assert "ZeroDivisionError: the law divided by zero" in fails.error
    assert "Traceback (most recent call last)" in fails.error
    assert "t = 0.5" in fails.error
    assert report["python"].status == report["built-in"].status == "ok"
    assert report["python"].metrics == report["built-in"].metrics


def test_parameters_are_validated_like_a_built_ins():
    with pytest.raises(ctrlbench.SuiteError) as raised:
        ctrlbench.simulate("python-pd", {"kp": -1.0})
    assert raised.value.path == "controller.params.kp"
    assert "kp > 0" in str(raised.value)
    with pytest.raises(ctrlbench.SuiteError, match="unknown key 'kq'"):
        ctrlbench.simulate("python-pd", {"kq": 1.0})
    described = ctrlbench.describe("python-pd")
    assert described["origin"] == "python"
    assert [p["name"] for p in described["parameters"]] == ["kp", "kd"]
    assert described["parameters"][0]["range"] == "kp > 0"


def test_registration_rules():
    assert {"name": "python-pd", "origin": "python",
            "summary": "PD with gravity compensation, u = G(q) - Kp (q - qd) - Kd (dq - dqd)."} \
        in ctrlbench.controllers()

    class Shadow(PythonPd):
        name = "pd"

    with pytest.raises(ValueError, match="taken by a built-in controller"):
        ctrlbench.register(Shadow)

    class Again(PythonPd):
        name = "python-pd"
        summary = "registered again"

    ctrlbench.register(Again)  # a notebook cell run twice replaces the class
    assert {"name": "python-pd", "origin": "python", "summary": "registered again"} \
        in ctrlbench.controllers()
    ctrlbench.register(PythonPd)

    class BadDefault(ctrlbench.Controller):
        name = "bad-default"
        parameters = [ctrlbench.Parameter.number("k", -1.0, greater_than=0)]

    with pytest.raises(ValueError, match="the default -1 is outside k > 0"):
        ctrlbench.register(BadDefault)


def test_report_names_the_python_controllers_and_timing_their_cost():
    report = ctrlbench.run({"name": "one", "runs": [
        {"id": "p", "controller": {"type": "python-pd"}, "horizon": 0.2,
         "initial_state": {"q": [1.0, 1.0]}}]})
    assert report.json["provenance"]["python_controllers"] == [
        {"name": "python-pd", "origin": "python", "class": f"{__name__}.PythonPd"}]
    timing = report["p"].timing(passes=2, warmup_passes=1)
    assert timing["origin"] == "python" and timing["controller"] == "python-pd"
    assert timing["updates"] == 2 * len(report["p"].t)
    assert timing["median_ns"] > 0
    # Allocations are not counted inside the interpreter: absent, not a false 0.
    assert "allocations" not in timing
    assert report["p"].statistics["controller_allocations"] is None


def test_returning_the_wrong_size_is_an_error_run():
    class Short(ctrlbench.Controller):
        name = "python-short"

        def compute(self, t, q, dq, reference, state):
            return np.zeros(1)

    ctrlbench.register(Short)
    run = ctrlbench.simulate("python-short", horizon=0.1)
    assert run.status == "error"
    assert "returned a torque of 1 entries; expected 2" in run.error

