"""The time series are NumPy arrays over the run's own memory, where the docs say so."""

import gc

import numpy as np

import ctrlbench
from conftest import SUITES


def data_address(array):
    return array.__array_interface__["data"][0]


def test_logged_series_are_read_only_views_without_a_copy():
    run = ctrlbench.run(SUITES / "paper.json", only="ic-1.0")["ic-1.0"]
    for name in ("t", "q", "dq", "qd", "dqd", "u", "u_cmd", "states", "signals"):
        first, second = getattr(run, name), getattr(run, name)
        assert not first.flags.owndata, name
        assert not first.flags.writeable, name
        # Two reads view the same memory: nothing was copied to make either.
        assert data_address(first) == data_address(second), name
        assert np.shares_memory(first, second), name
    assert run.q.shape == (10001, 2) and run.states.shape == (10001, 2)
    assert run.signals.shape == (10001, len(run.signal_names))
    # e = q - qd is computed: a new array each time, equal to the difference.
    assert run.e.flags.owndata
    np.testing.assert_array_equal(run.e, run.q - run.qd)


def test_an_array_keeps_its_run_alive():
    q = ctrlbench.run(SUITES / "paper.json", only="ic-1.0")["ic-1.0"].q
    expected = q.copy()
    gc.collect()
    # The report and the run are gone; the array still views valid memory.
    np.testing.assert_array_equal(q, expected)
    assert q[0, 0] == 1.0 and q[0, 1] == 1.0  # q(0) of ic-1.0


def test_initial_samples_are_the_runs_initial_state():
    run = ctrlbench.simulate("pd", initial_state=([0.3, -0.2], [0.05, 0.0]), horizon=0.5)
    np.testing.assert_array_equal(run.q[0], [0.3, -0.2])
    np.testing.assert_array_equal(run.dq[0], [0.05, 0.0])
    assert run.t[0] == 0.0 and run.t[-1] == 0.5
