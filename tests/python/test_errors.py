"""Suite errors raise ctrlbench.SuiteError with the command's message and its parts."""

import json

import pytest

import ctrlbench
from conftest import SUITES


def test_suite_file_error_carries_file_line_and_path(tmp_path, executable):
    import subprocess
    suite = tmp_path / "bad.json"
    suite.write_text('{\n  "name": "bad",\n  "runs": [\n    {"id": "a",\n'
                     '     "controller": {"type": "aptbc", "params": {"Ts": -5}},\n'
                     '     "initial_state": {"q": [1, 1]}}\n  ]\n}\n')
    with pytest.raises(ctrlbench.SuiteError) as raised:
        ctrlbench.load_suite(suite)
    error = raised.value
    assert error.file == str(suite)
    assert error.line == 5
    assert error.path == "runs[0].controller.params.Ts"
    assert "Ts > 0" in error.detail
    # The same text as the command prints, after its "error: ".
    cli = subprocess.run([executable, "run", str(suite), "--dry-run"], capture_output=True,
                         text=True)
    assert cli.returncode == 2
    assert cli.stderr.splitlines()[0] == f"error: {error}"
    assert isinstance(error, ValueError)


def test_dict_suite_error_has_a_path_and_no_line():
    with pytest.raises(ctrlbench.SuiteError) as raised:
        ctrlbench.run({"name": "d", "runs": [{"id": "a", "controller": {"type": "pd"},
                                              "initial_state": {"q": [1, 1]},
                                              "horizon": "long"}]})
    assert raised.value.file == "<dict>"
    assert raised.value.line is None
    assert raised.value.path == "runs[0].horizon"


def test_unknown_run_id_and_unknown_controller():
    with pytest.raises(ctrlbench.SuiteError, match="only: no run with id 'ic-1.1'"):
        ctrlbench.run(SUITES / "paper.json", only="ic-1.1")
    with pytest.raises(ctrlbench.SuiteError, match="unknown controller 'aptbx'"):
        ctrlbench.describe("aptbx")


def test_not_a_number_is_refused_before_anything_runs():
    with pytest.raises(ctrlbench.SuiteError, match="NaN"):
        ctrlbench.simulate("pd", {"kp": float("nan")})


def test_report_that_is_not_a_report(tmp_path):
    bad = tmp_path / "report.json"
    bad.write_text(json.dumps({"schema": "something else"}))
    with pytest.raises(ctrlbench.SuiteError) as raised:
        ctrlbench.read_report(tmp_path)
    assert raised.value.file == str(bad)


def test_timing_options_are_checked_before_anything_is_timed():
    report = ctrlbench.run({"name": "one", "runs": [
        {"id": "a", "controller": {"type": "pd"}, "horizon": 0.2,
         "initial_state": {"q": [1.0, 1.0]}}]})
    run = report["a"]
    for kwargs, message in [({"passes": 0}, "passes: 0 timed passes; allowed: 1 to 1000000"),
                            ({"rate_hz": float("nan")}, "rate_hz: nan is not a control rate"),
                            ({"warmup_passes": -1}, "warmup_passes: -1 warm-up passes"),
                            ({"passes": 1000000}, "timed updates, more than the limit of 50000000")]:
        with pytest.raises(ctrlbench.SuiteError, match=message):
            run.timing(**kwargs)
    assert run.timing(passes=1, warmup_passes=0)["updates"] == len(run.t)


def test_read_report_reads_csv_columns_by_name_and_refuses_a_short_header(cli_paper_report,
                                                                         tmp_path):
    import shutil
    _, folder = cli_paper_report
    copy = tmp_path / "copy"
    shutil.copytree(folder, copy)
    report = ctrlbench.read_report(copy)
    run = report.runs[0]
    q, t, signals = run.q, run.t, run.signals  # read before the file is changed
    csv = copy / run.entry["timeseries"]
    lines = csv.read_text().splitlines()
    header = lines[0].split(",")
    # Columns by name: the file's own columns, in any order, give the same arrays.
    rows = [line.split(",") for line in lines]
    order = list(reversed(range(len(header))))
    csv.write_text("\n".join(",".join(row[k] for k in order) for row in rows) + "\n")
    reordered = ctrlbench.read_report(copy).runs[0]
    assert (reordered.q == q).all() and (reordered.t == t).all()
    assert signals.shape[1] > 0 and (reordered.signals == signals).all()
    # A header that lacks columns is refused with the file and line, not read as empty arrays.
    csv.write_text("\n".join(",".join(row[:3]) for row in rows) + "\n")
    with pytest.raises(ctrlbench.SuiteError, match=r":1: the header has no column dq1, dq2"):
        ctrlbench.read_report(copy).runs[0].q
    # Rows of another length than the header.
    csv.write_text(lines[0] + "\n" + ",".join(rows[1][:-1]) + "\n")
    with pytest.raises(ctrlbench.SuiteError, match=r"its rows have \d+ values and its header"):
        ctrlbench.read_report(copy).runs[0].q


def test_a_number_past_a_double_is_a_suite_error_with_a_cut_echo():
    with pytest.raises(ctrlbench.SuiteError, match=r"number overflow parsing '1000.*\(337 more "
                                                   r"bytes\)'; allowed: numbers within"):
        ctrlbench.simulate(controller="pd", horizon=10**400)
