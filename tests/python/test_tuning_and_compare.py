"""tune() and compare() run what `ctrlbench tune` and `ctrlbench compare` run: the same tuned.json
as the command, the paired statistics of a by-hand pairing, and a controller written in Python
tuned next to the built-in law it implements."""

import json
import pathlib
import statistics
import subprocess

import pytest

import ctrlbench
from conftest import SOURCE_DIR
from test_python_controller import PythonPd

DATA = SOURCE_DIR / "tests" / "data"


class TunablePythonPd(PythonPd):
    """The built-in pd's law, u = G0(q) - Kp e - Kd de, with its parameters and defaults."""

    name = "python-pd-tunable"


ctrlbench.register(TunablePythonPd)


def test_tune_writes_the_tuned_json_of_the_command(executable, tmp_path):
    suite = DATA / "tuning_known_optimum.json"
    cli = tmp_path / "cli"
    subprocess.run([executable, "tune", str(suite), "--out", str(cli), "--quiet"], check=True)
    tuning = ctrlbench.tune(suite, jobs=2)
    saved = pathlib.Path(tuning.save(tmp_path / "python"))
    assert saved.read_bytes() == (cli / "tuned.json").read_bytes()
    assert (saved.parent / "comparison.md").read_bytes() == (cli / "comparison.md").read_bytes()
    assert tuning.sections == ["tuning"]
    assert tuning.params("computed-torque") == json.loads(
        (cli / "tuned.json").read_text())["sections"][0]["controllers"][0]["params"]
    # The table has a tuned and a default row for the one controller.
    table = tuning.table()
    assert list(table["controller"]) == ["computed-torque", "computed-torque"]
    with pytest.raises(ctrlbench.SuiteError, match="allowed: tuning"):
        tuning.table(section="nope")
    with pytest.raises(ctrlbench.SuiteError, match="force=True"):
        tuning.save(tmp_path / "python")


def test_a_python_controller_is_tuned_next_to_the_built_in_law_it_implements():
    # Both laws on the exact model from the same cases and seed: the same optimum of kd.
    grid = [{"path": "controller.type", "values": ["pd", "python-pd-tunable"]}]
    suite = {
        "name": "python-tuned",
        "defaults": {
            "plant": {"type": "two-link-arm", "true": {"m1": 1.5, "m2": 0.5},
                      "nominal": {"m1": 1.5, "m2": 0.5}},
            "controller": {"type": "pd"},
            "reference": {"type": "sinusoid", "params": {"offset": 0, "amplitude": 0}},
            "disturbance": {"type": "none"},
            "initial_state": {"q": [0.5, -0.5], "dq": [0, 0]},
            "horizon": 2, "mode": "continuous", "integrator": {"type": "rk4", "dt": 0.002},
            "log_period": 0.002},
        "sweeps": [
            {"id": "train", "grid": grid, "random": {"count": 2, "seed": 11, "axes": [
                {"path": "initial_state.q", "distribution": "uniform", "low": 0.5,
                 "high": 1.5, "apply": "scale"}]}},
            {"id": "test", "grid": grid, "random": {"count": 2, "seed": 12, "axes": [
                {"path": "initial_state.q", "distribution": "uniform", "low": 0.5,
                 "high": 1.5, "apply": "scale"}]}}],
        "tuning": {
            "training": "train", "test": "test",
            "controllers": {name: [{"name": "kd", "low": 1, "high": 100, "scale": "log"}]
                            for name in ("pd", "python-pd-tunable")},
            "objective": {"metric": "itae", "aggregate": "mean"},
            "budget": [{"metric": "peak_torque", "aggregate": "max", "at_most": 1000}],
            "optimizer": {"global_evaluations": 12, "local_evaluations": 12, "seed": 3}}}
    tuning = ctrlbench.tune(suite, jobs=2)
    entries = {entry["type"]: entry for entry in tuning.json["sections"][0]["controllers"]}
    built_in, python = entries["pd"], entries["python-pd-tunable"]
    assert python["feasible"] and built_in["feasible"]
    # NumPy and Eigen round differently in the last bits; the optimizer's path may then part a
    # little, not its optimum.
    assert python["training"]["objective"] == pytest.approx(built_in["training"]["objective"],
                                                            rel=1e-6)
    assert python["free"]["kd"] == pytest.approx(built_in["free"]["kd"], rel=1e-4)
    # tuned.json says where each law's code came from.
    assert built_in["origin"] == {"kind": "built-in"}
    assert python["origin"] == {"kind": "python"}


def test_compare_gives_the_paired_statistics_of_a_by_hand_pairing():
    report = ctrlbench.run(DATA / "sweep_small.json", jobs=2)
    itae = {"aptbc": {}, "pd": {}}
    for entry in report.json["runs"]:
        if isinstance(entry.get("sweep"), dict):
            itae[entry["controller"]["type"]][entry["sweep"]["sample"]] = entry["metrics"]["itae"]
    differences = [itae["pd"][k] - itae["aptbc"][k] for k in sorted(itae["pd"])]
    assert len(differences) == 20 and min(differences) > 0
    table = ctrlbench.compare(report, "aptbc", ["itae", "peak_torque"], resamples=200)
    row = table[table["metric"] == "itae"].iloc[0]
    assert row["controller"] == "pd"
    assert row["pairs"] == 20
    assert row["median difference"] == pytest.approx(statistics.median(differences), rel=1e-12)
    # Every difference positive: the exact two-sided p-value of the signed-rank test is
    # 2 / 2^20, the all-positive and all-negative sign patterns alone.
    assert row["p"] == pytest.approx(2.0 ** -19, rel=1e-9)
    assert row["significant"] == "worse"
    assert "Holm-Bonferroni" in table.attrs["legend"]
    with pytest.raises(ctrlbench.SuiteError, match="no sweep run of 'ptbc'"):
        ctrlbench.compare(report, "ptbc", "itae")
