"""Shared fixtures of the Python module's tests. CTest runs each file with PYTHONPATH naming the
build tree's package and CTRLBENCH_EXECUTABLE, CTRLBENCH_SOURCE_DIR and CTRLBENCH_BUILD_DIR
set (tests/python/CMakeLists.txt)."""

import json
import os
import pathlib
import subprocess

import pytest

SOURCE_DIR = pathlib.Path(os.environ.get("CTRLBENCH_SOURCE_DIR",
                                         pathlib.Path(__file__).resolve().parents[2]))
SUITES = SOURCE_DIR / "benchmarks" / "suites"


@pytest.fixture(scope="session")
def executable():
    return os.environ["CTRLBENCH_EXECUTABLE"]


@pytest.fixture(scope="session")
def cli_paper_report(executable, tmp_path_factory):
    """The paper suite through the command: its report.json and the folder holding it."""
    out = tmp_path_factory.mktemp("cli") / "paper"
    subprocess.run([executable, "run", str(SUITES / "paper.json"), "--out", str(out), "--quiet"],
                   check=True, stdout=subprocess.DEVNULL)
    return json.loads((out / "report.json").read_text()), out
