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
