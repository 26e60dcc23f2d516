#!/usr/bin/env python3
"""What running a suite from Python costs beside the ctrlbench command, measured side by side.

Alternating rounds of, for the same suite and job count:
  cli        `ctrlbench run SUITE --out TMP --force --quiet` (a process; writes report and CSVs)
  python     `python3 -c "import ctrlbench; ctrlbench.run(SUITE)"` (a process: interpreter,
             NumPy and module import, the runs, the report as Python objects)
  in-process ctrlbench.run(SUITE) in this interpreter, the module already imported (a notebook)
  numpy      `python3 -c "import numpy"`: what any NumPy program pays to start, which
             "python" less this leaves to ctrlbench
Prints the median wall time of each and its ratio to the command's.

    PYTHONPATH=build/python python3 benchmarks/python/module_overhead.py \
        --ctrlbench build/ctrlbench [--suite benchmarks/suites/paper.json] [--rounds 15]
"""

import argparse
import os
import pathlib
import statistics
import subprocess
import sys
import tempfile
import time

import ctrlbench

ROOT = pathlib.Path(__file__).resolve().parents[2]


def timed(call):
    start = time.perf_counter()
    call()
    return time.perf_counter() - start


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--ctrlbench", required=True, help="the ctrlbench executable")
    parser.add_argument("--suite", default=str(ROOT / "benchmarks" / "suites" / "paper.json"))
    parser.add_argument("--rounds", type=int, default=15)
    parser.add_argument("--jobs", type=int, default=2)
    arguments = parser.parse_args()

    environment = dict(os.environ)
    program = (f"import ctrlbench; ctrlbench.run({arguments.suite!r}, jobs={arguments.jobs})")
    times = {"cli": [], "python": [], "in-process": [], "numpy": []}
    with tempfile.TemporaryDirectory() as folder:
        cli = [arguments.ctrlbench, "run", arguments.suite, "--out", folder, "--force",
               "--quiet", "--jobs", str(arguments.jobs)]
        steps = {
            "cli": lambda: subprocess.run(cli, check=True, stdout=subprocess.DEVNULL),
            "python": lambda: subprocess.run([sys.executable, "-c", program], check=True,
                                             env=environment),
            "in-process": lambda: ctrlbench.run(arguments.suite, jobs=arguments.jobs),
            "numpy": lambda: subprocess.run([sys.executable, "-c", "import numpy"], check=True,
                                            env=environment),
        }
        for step in steps.values():  # warm-up: page cache, first imports
            step()
        for _ in range(arguments.rounds):
            for name, step in steps.items():
                times[name].append(timed(step))
    reference = statistics.median(times["cli"])
    print(f"suite {pathlib.Path(arguments.suite).name}, {arguments.jobs} jobs, "
          f"{arguments.rounds} alternating rounds")
    for name, samples in times.items():
        median = statistics.median(samples)
        print(f"  {name:<11} median {median * 1000:8.1f} ms   {median / reference:5.3f} x cli")
    own = statistics.median(times["python"]) - statistics.median(times["numpy"])
    print(f"  python less numpy's start: {own * 1000:.1f} ms   {own / reference:5.3f} x cli")


if __name__ == "__main__":
    main()
