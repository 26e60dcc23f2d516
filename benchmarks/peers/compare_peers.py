#!/usr/bin/python3
"""The paper run ic-1.0 in ctrlbench, Numba and NumPy, side by side in one process run.

1. Checks that the peers compute the same run: q at t = 10 s from each peer against the last row
   of ctrlbench's CSV (within 1e-9 rad), and the whole 1 ms log of q (within 1e-9 rad).
2. Times, in alternation, REPEATS runs of each (ctrlbench: BM_PaperRun_Continuous_10s, one
   Google Benchmark repetition per round, the run in process with its log and metrics; Numba:
   the compiled run, compilation excluded; NumPy: one run, it is slow), and prints the medians
   and the ratios.

Usage: benchmarks/peers/compare_peers.py [--build build] [--repeats 5] [--numpy-repeats 1]
       [--skip-numpy] [--check-only]
--check-only does step 1 alone (the CTest test peers.agree_with_ctrlbench).
Needs Debian's python3-numba and python3-numpy (for /usr/bin/python3).
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, HERE)

import numpy as np  # noqa: E402

import paper_run_numba  # noqa: E402
import paper_run_numpy  # noqa: E402

TOLERANCE = 1e-9  # rad


def ctrlbench_log(build):
    """q over the run as ctrlbench logs it (the CSV of `ctrlbench run --only ic-1.0`)."""
    with tempfile.TemporaryDirectory() as out:
        subprocess.run([os.path.join(build, "ctrlbench"), "run",
                        os.path.join(SOURCE, "benchmarks/suites/paper.json"), "--only", "ic-1.0",
                        "--out", out, "--quiet"], check=True, stdout=subprocess.DEVNULL)
        data = np.genfromtxt(os.path.join(out, "runs", "ic-1.0.csv"), delimiter=",", names=True)
    return np.column_stack([data["q1"], data["q2"]])


def ctrlbench_seconds(build):
    """One repetition of BM_PaperRun_Continuous_10s: its real time in seconds."""
    with tempfile.NamedTemporaryFile(suffix=".json") as result:
        subprocess.run([os.path.join(build, "benchmarks", "ctrlbench_benchmarks"),
                        "--benchmark_filter=^BM_PaperRun_Continuous_10s$",
                        "--benchmark_repetitions=1", f"--benchmark_out={result.name}",
                        "--benchmark_out_format=json"], check=True, stdout=subprocess.DEVNULL,
                       stderr=subprocess.DEVNULL)
        row = json.load(open(result.name))["benchmarks"][0]
    assert row["time_unit"] == "ms", row["time_unit"]
    return row["real_time"] / 1e3


def timed(run):
    start = time.perf_counter()
    run()
    return time.perf_counter() - start


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--build", default=os.path.join(SOURCE, "build"))
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--numpy-repeats", type=int, default=1)
    parser.add_argument("--skip-numpy", action="store_true")
    parser.add_argument("--check-only", action="store_true")
    args = parser.parse_args()

    reference = ctrlbench_log(args.build)
    paper_run_numba.compile_now()
    peers = {"numba": paper_run_numba.run}
    if not args.skip_numpy:
        peers["numpy"] = paper_run_numpy.run
    agree = True
    for name, run in peers.items():
        q_end, log = run()
        end_error = float(np.max(np.abs(q_end - reference[-1])))
        log_error = float(np.max(np.abs(log - reference)))
        ok = end_error <= TOLERANCE and log_error <= TOLERANCE
        agree = agree and ok
        print(f"{name:9s} |q(10) - ctrlbench| = {end_error:.2e} rad, max over the 1 ms log "
              f"{log_error:.2e} rad: {'agrees' if ok else 'DISAGREES'} (tolerance {TOLERANCE:g})")
    if not agree:
        return 1
    if args.check_only:
        return 0

    times = {"ctrlbench": [], "numba": [], "numpy": []}
    for round_index in range(args.repeats):
        times["ctrlbench"].append(ctrlbench_seconds(args.build))
        times["numba"].append(timed(paper_run_numba.run))
        if not args.skip_numpy and round_index < args.numpy_repeats:
            times["numpy"].append(timed(paper_run_numpy.run))
    medians = {k: statistics.median(v) for k, v in times.items() if v}
    print(f"\nthe 10 s paper run (RK4, dt = 1e-4 s), medians of {args.repeats} alternating "
          "rounds:")
    for name, median in medians.items():
        runs = len(times[name])
        ratio = median / medians["ctrlbench"]
        print(f"  {name:9s} {median * 1e3:9.1f} ms  ({runs} run{'s' if runs > 1 else ''}; "
              f"{ratio:6.2f} x ctrlbench)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
