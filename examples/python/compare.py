#!/usr/bin/env python3
"""Every built-in controller on the paper's scenario (benchmarks/suites/compare.json), run from
Python: a DataFrame of the comparison, and a figure of the tracking error of each law.

    PYTHONPATH=build/python python3 examples/python/compare.py [--out compare.png]
"""

import argparse
import pathlib

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import ctrlbench  # noqa: E402

SUITE = pathlib.Path(__file__).resolve().parents[2] / "benchmarks" / "suites" / "compare.json"


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--out", default="compare.png", help="the figure's file (PNG or SVG)")
    arguments = parser.parse_args()

    report = ctrlbench.run(SUITE)
    table = report.table(rows="controllers",
                         metrics=["settling_time@0.01", "iae", "peak_torque", "torque_energy"])
    print(table.to_string(index=False))

    # The paper's initial state without a torque limit: one curve per law.
    runs = [run for run in report if run.id.endswith(".near.free")]
    figure, axis = plt.subplots(figsize=(7, 4))
    for run in runs:
        axis.semilogy(run.t, np.abs(run.e).max(axis=1), label=run.controller, linewidth=1)
    axis.set_xlabel("t [s]")
    axis.set_ylabel("max |e_i| [rad]")
    axis.set_title("Tracking error, q(0) = [1, 1], no torque limit")
    axis.legend(ncol=2, fontsize="small")
    figure.tight_layout()
    figure.savefig(arguments.out)
    print(f"figure: {arguments.out}")


if __name__ == "__main__":
    main()
