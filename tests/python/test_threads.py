"""The GIL is released while C++ runs: Python threads go on, and Ctrl-C stops a suite."""

import os
import signal
import threading
import time

import pytest

import ctrlbench
from conftest import SUITES


def test_a_python_thread_makes_progress_while_a_suite_runs():
    suite = ctrlbench.load_suite(SUITES / "paper.json")
    counts = []
    running = threading.Event()
    finished = threading.Event()

    def count():
        n = 0
        running.set()
        while not finished.is_set():
            n += 1
            if n % 1000 == 0:
                counts.append(time.perf_counter())
        return n

    counter = threading.Thread(target=count)
    counter.start()
    running.wait()
    start = time.perf_counter()
    ctrlbench.run(suite, jobs=1)
    end = time.perf_counter()
    finished.set()
    counter.join()
    during = [t for t in counts if start <= t <= end]
    # With the GIL held for the whole suite (about 0.5 s) the counter would stop; released, it
    # counts all along: in every tenth of the run's duration.
    assert end - start > 0.1
    tenths = {int(10 * (t - start) / (end - start)) for t in during}
    assert tenths >= set(range(1, 9)), sorted(tenths)


def test_ctrl_c_stops_the_runs_and_raises_keyboard_interrupt():
    suite = ctrlbench.load_suite(SUITES / "paper.json")
    timer = threading.Timer(0.2, lambda: os.kill(os.getpid(), signal.SIGINT))
    start = time.perf_counter()
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        # One thread, six runs of 0.1 s each, five times over: far longer than 0.2 s.
        for _ in range(5):
            ctrlbench.run(suite, jobs=1)
    elapsed = time.perf_counter() - start
    timer.join()
    # Stopped within one poll (50 ms) and one RK4 step of the signal, not at the end.
    assert elapsed < 1.0, elapsed


def test_ctrl_c_stops_a_slow_python_controller_at_its_next_update():
    # 20 ms an update and one log instant at the end of a 2 s run (2000 updates): stopping
    # only at a log instant would take 40 s.
    class Slow(ctrlbench.Controller):
        name = "python-slow"

        def compute(self, t, q, dq, reference, state):
            time.sleep(0.02)
            return -10.0 * (q - reference.qd)

    ctrlbench.register(Slow)
    suite = {"name": "slow", "runs": [
        {"id": "slow", "controller": {"type": "python-slow"}, "horizon": 2, "log_period": 2,
         "mode": "sampled-data", "control_period": 0.001,
         "integrator": {"type": "rk4", "dt": 0.001}, "initial_state": {"q": [1.0, 1.0]}}]}
    timer = threading.Timer(0.3, lambda: os.kill(os.getpid(), signal.SIGINT))
    start = time.perf_counter()
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        ctrlbench.run(suite, jobs=1)
    elapsed = time.perf_counter() - start
    timer.join()
    # The signal at 0.3 s, one poll (50 ms) and the update in flight (20 ms).
    assert elapsed < 1.5, elapsed
