"""ctrlbench.run gives what the command gives: the same metrics, tables and time series."""

import csv
import io
import json
import subprocess

import numpy as np
import pytest

import ctrlbench
from conftest import SOURCE_DIR, SUITES


def test_paper_suite_metrics_equal_the_command_report(cli_paper_report):
    cli, _ = cli_paper_report
    report = ctrlbench.run(SUITES / "paper.json", jobs=2)
    assert report.ids == [run["id"] for run in cli["runs"]]
    for run, cli_run in zip(report.runs, cli["runs"]):
        assert run.status == cli_run["status"] == "ok"
        # Exactly equal: JSON text carries every double bit for bit both ways.
        assert run.metrics == cli_run["metrics"]
        assert run.entry["controller"] == cli_run["controller"]
    assert report.json["bound_summary"] == cli["bound_summary"]
    assert report.json["suite"] == cli["suite"]


def test_only_selects_runs_in_suite_order():
    report = ctrlbench.run(SUITES / "paper.json", only=["kappa-0.9", "ic-1.0"])
    assert report.ids == ["ic-1.0", "kappa-0.9"]


def test_sweep_selects_a_sweeps_runs_as_the_command_does(tmp_path, executable):
    suite = SOURCE_DIR / "tests" / "data" / "tuning_known_optimum.json"
    report = ctrlbench.run(suite, sweep="test")
    assert report.ids == ["test.s0", "test.s1", "test.s2"]
    subprocess.run([executable, "run", str(suite), "--sweep", "test", "--out", str(tmp_path),
                    "-q"], check=True)
    cli = json.loads((tmp_path / "report.json").read_text())
    assert [run.metrics for run in report.runs] == [run["metrics"] for run in cli["runs"]]
    with pytest.raises(ctrlbench.SuiteError, match="sweep: no sweep with id 'tset'"):
        ctrlbench.run(suite, sweep="tset")


def test_table_equals_the_command_csv_table(cli_paper_report, executable):
    _, folder = cli_paper_report
    report = ctrlbench.read_report(folder)
    for rows in ("runs", "controllers"):
        text = subprocess.run([executable, "table", str(folder / "report.json"), "--rows", rows,
                               "--format", "csv"], check=True, capture_output=True,
                              text=True).stdout
        header, *lines = list(csv.reader(io.StringIO(text)))
        frame = report.table(rows=rows)
        assert list(frame.columns) == header
        assert len(frame) == len(lines)
        for k, line in enumerate(lines):
            for name, cell in zip(header, line):
                value = frame[name].iloc[k]
                if isinstance(value, float):
                    assert value == float(cell), (name, cell)
                else:
                    assert str(value) == cell


def test_read_report_arrays_equal_the_run_in_memory(cli_paper_report):
    _, folder = cli_paper_report
    from_file = ctrlbench.read_report(folder)["ic-1.0"]
    in_memory = ctrlbench.run(SUITES / "paper.json", only="ic-1.0")["ic-1.0"]
    assert from_file.metrics == in_memory.metrics
    for name in ("t", "q", "dq", "qd", "dqd", "e", "u", "u_cmd", "states", "signals"):
        # The CSV holds the shortest decimal text of each double: it reads back exactly.
        np.testing.assert_array_equal(getattr(from_file, name), getattr(in_memory, name),
                                      err_msg=name)


def test_simulate_is_the_suite_run_it_describes():
    suite_run = ctrlbench.run(SUITES / "paper.json", only="kappa-0.6")["kappa-0.6"]
    params = dict(ctrlbench.load_suite(SUITES / "paper.json").runs[4]["controller"]["params"])
    alone = ctrlbench.simulate(
        "aptbc", params, plant={"type": "two-link-arm", "true": {"m1": 1.2, "m2": 0.4},
                                "nominal": {"m1": 1.5, "m2": 0.5}},
        reference="paper", disturbance="paper", initial_state=([1.0, 1.0], [0.1, 0.1]),
        horizon=10, integrator={"type": "rk4", "dt": 1e-4}, log_period=1e-3,
        metrics={"settling_bands": [0.01, 0.001], "steady_window_start": 5}, id="kappa-0.6")
    assert alone.metrics == suite_run.metrics
    np.testing.assert_array_equal(alone.q, suite_run.q)


def test_catalogue_matches_the_command(executable):
    listed = subprocess.run([executable, "list", "controllers"], check=True, capture_output=True,
                            text=True).stdout.split("\n")
    names = [line.split()[0] for line in listed if line.strip()]
    assert [c["name"] for c in ctrlbench.controllers() if c["origin"] == "built-in"] == names
    described = subprocess.run([executable, "describe", "aptbc", "--json"], check=True,
                               capture_output=True, text=True).stdout
    import json
    assert ctrlbench.describe("aptbc") == json.loads(described)


def test_a_suite_dict_gets_simulates_initial_state_on_the_default_arm():
    # No initial state anywhere: the paper's, as simulate() gives, for a run and a sweep alike.
    report = ctrlbench.run({"runs": [{"id": "a", "controller": {"type": "pd"}, "horizon": 1}],
                            "sweeps": [{"id": "s", "run": {"horizon": 1},
                                        "grid": [{"path": "controller.type",
                                                  "values": ["pd", "smc"]}]}]})
    alone = ctrlbench.simulate("pd", horizon=1, id="a")
    assert report.runs[0].metrics == alone.metrics
    assert report.runs[0].entry["initial_state"] == {"q": [1.0, 1.0], "dq": [0.1, 0.1]}
    assert [run.entry["initial_state"]["q"] for run in report.runs[1:]] == [[1.0, 1.0]] * 2
    # A run on another arm, or with its own initial state, is left as given.
    with pytest.raises(ctrlbench.SuiteError, match="initial_state"):
        ctrlbench.run({"runs": [{"id": "b", "plant": {"type": "two-link-arm"},
                                 "controller": {"type": "pd"}, "horizon": 1}]})
    given = ctrlbench.run({"runs": [{"id": "c", "horizon": 1, "controller": {"type": "pd"},
                                     "initial_state": {"q": [0.2, 0.1], "dq": [0, 0]}}]})
    assert given.runs[0].entry["initial_state"]["q"] == [0.2, 0.1]


def test_save_writes_the_folder_the_command_writes(cli_paper_report, tmp_path, executable):
    cli, folder = cli_paper_report
    report = ctrlbench.run(SUITES / "paper.json", jobs=2)
    saved = report.save(tmp_path / "saved")
    # What `ctrlbench run --out` writes: the same report but for what a process cannot share
    # (the module counts no allocations: null), and the same bytes of every CSV.
    def without_allocation_counts(text):
        document = json.loads(text)
        for run in document["runs"]:
            run["statistics"].pop("controller_allocations")
        return document
    assert without_allocation_counts((tmp_path / "saved" / "report.json").read_text()) == \
        without_allocation_counts((folder / "report.json").read_text())
    for run in cli["runs"]:
        assert (tmp_path / "saved" / run["timeseries"]).read_bytes() == \
            (folder / run["timeseries"]).read_bytes()
    # The commands read it, and so does read_report.
    subprocess.run([executable, "table", saved], check=True, capture_output=True)
    again = ctrlbench.read_report(tmp_path / "saved")
    assert np.array_equal(again["ic-1.0"].e, report["ic-1.0"].e)
    # An earlier report is replaced only when asked; a read report is saved already.
    with pytest.raises(ctrlbench.SuiteError, match="holds an earlier report"):
        report.save(tmp_path / "saved")
    report.save(tmp_path / "saved", force=True)
    with pytest.raises(ValueError, match="only a report run\\(\\) made can be saved"):
        again.save(tmp_path / "other")
