#!/usr/bin/env python3
"""What the web page costs, against its budgets, with `ctrlbench plot`'s figure files beside it.

Runs the paper suite and the 1600-run Monte Carlo suite once (or takes their reports from
--reports DIR, with DIR/paper and DIR/monte-carlo), then in alternating rounds times
  html  `ctrlbench html REPORT --out TMP` (the whole command: reading report.json and the CSVs,
        the tables, charts, static figures, writing index.html)
  plot  `ctrlbench plot REPORT --out TMP` (the same figure model drawn into SVG, PDF and PNG
        files), paper suite only
and prints the median wall time and the page's size against the budgets:
  paper:       at most 1 MB, built in at most 2 s
  monte-carlo: at most 5 MB, built in at most 10 s
Exit status 1 when a budget is exceeded.

    python3 benchmarks/web_page_cost.py --ctrlbench build/ctrlbench [--rounds 7]
"""

import argparse
import pathlib
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = pathlib.Path(__file__).resolve().parents[1]
BUDGETS = {"paper": (1_000_000, 2.0), "monte-carlo": (5_000_000, 10.0)}


def timed(command):
    start = time.perf_counter()
    subprocess.run(command, check=True, stdout=subprocess.DEVNULL)
    return time.perf_counter() - start


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--ctrlbench", default=str(ROOT / "build" / "ctrlbench"))
    parser.add_argument("--rounds", type=int, default=7)
    parser.add_argument("--reports", help="a folder with paper/ and monte-carlo/ reports")
    args = parser.parse_args()
    exe = args.ctrlbench
    with tempfile.TemporaryDirectory() as tmp:
        tmp = pathlib.Path(tmp)
        reports = pathlib.Path(args.reports) if args.reports else tmp / "reports"
        for name in BUDGETS:
            if not (reports / name / "report.json").exists():
                subprocess.run([exe, "run", str(ROOT / "benchmarks" / "suites" / f"{name}.json"),
                                "--out", str(reports / name), "--quiet"], check=True,
                               stdout=subprocess.DEVNULL)
        times = {name: [] for name in BUDGETS}
        plot_times = []
        for _ in range(args.rounds):
            for name in BUDGETS:
                times[name].append(timed([exe, "html", str(reports / name / "report.json"),
                                          "--out", str(tmp / f"page-{name}")]))
            plot_times.append(timed([exe, "plot", str(reports / "paper" / "report.json"),
                                     "--out", str(tmp / "figures")]))
        over = False
        print(f"{'page':<12} {'runs':>5} {'size':>10} {'budget':>8} {'median':>8} {'budget':>7}  verdict")
        for name, (size_budget, time_budget) in BUDGETS.items():
            size = (tmp / f"page-{name}" / "index.html").stat().st_size
            median = statistics.median(times[name])
            runs = sum(1 for _ in open(reports / name / "results.jsonl")) - 1
            ok = size <= size_budget and median <= time_budget
            over = over or not ok
            print(f"{name:<12} {runs:>5} {size / 1e6:>8.3f} MB {size_budget / 1e6:>5.0f} MB "
                  f"{median:>7.3f}s {time_budget:>6.0f}s  {'within budget' if ok else 'OVER BUDGET'}")
        plot_median = statistics.median(plot_times)
        paper = statistics.median(times["paper"])
        print(f"\nctrlbench plot (SVG, PDF and PNG) of the paper report: {plot_median:.3f} s "
              f"median, {plot_median / paper:.1f}x the page's {paper:.3f} s "
              f"({args.rounds} alternating rounds)")
    return 1 if over else 0


if __name__ == "__main__":
    sys.exit(main())
