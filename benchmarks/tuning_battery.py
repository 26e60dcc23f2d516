#!/usr/bin/env python3
"""The tuning battery: ctrlbench's tuner against optima computed without it.

Tunes tests/data/tuning_battery.json with `ctrlbench tune` (at the optimizer's default settings,
or with the settings given below) and prints, per problem and bound, the gap of the tuned
training objective to the known optimum (tests/data/tuning_battery_optima.json, written by
tests/tuning/known_optima.py), the budget's use, the evaluations and why each stage stopped, as
the Markdown table docs/tuning.md shows.

Usage: tuning_battery.py CTRLBENCH [--local cobyla|bobyqa|subplex] [--no-early-stopping]
                         [--out DIR]
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SUITE = os.path.join(ROOT, "tests", "data", "tuning_battery.json")
OPTIMA = os.path.join(ROOT, "tests", "data", "tuning_battery_optima.json")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("ctrlbench")
    parser.add_argument("--local", help="the local stage's method (default: the suite's default)")
    parser.add_argument("--no-early-stopping", action="store_true")
    parser.add_argument("--out", help="the tuning's folder (default: a temporary one)")
    args = parser.parse_args()
    with open(SUITE) as f:
        suite = json.load(f)
    with open(OPTIMA) as f:
        optima = {p["id"]: p["points"] for p in json.load(f)["problems"]}
    for section in suite["tuning"]:
        if args.local:
            section.setdefault("optimizer", {})["local"] = args.local
        if args.no_early_stopping:
            section["early_stopping"] = False
    with tempfile.TemporaryDirectory() as scratch:
        suite_path = os.path.join(scratch, "tuning_battery.json")
        with open(suite_path, "w") as f:
            json.dump(suite, f)
        out = args.out or os.path.join(scratch, "out")
        subprocess.run([args.ctrlbench, "tune", suite_path, "--out", out, "--force", "-q"],
                       check=True)
        with open(os.path.join(out, "tuned.json")) as f:
            tuned = json.load(f)
    print("| problem | bound | optimum | tuned | gap | budget used | evaluations | stages stopped |")
    print("|---|---|---|---|---|---|---|---|")
    worst = 0.0
    for section in tuned["sections"]:
        front = section.get("front")
        problem = front["id"] if front else section["id"]
        point = optima[problem][front["point"] if front else 0]
        entry = section["controllers"][0]
        objective = entry["training"]["objective"]
        gap = (objective - point["objective"]) / point["objective"]
        worst = max(worst, gap)
        budget = entry["training"]["budget"]
        used = (f"{budget[0]['value']:.6g} of {budget[0]['at_most']:g}" +
                (" (binds)" if point.get("binding") else "")) if budget else "-"
        stages = ", ".join(f"{s['algorithm']} {s['evaluations']}"
                           + (f" ({s['restarts']} restarts)" if s.get("restarts") else "")
                           + f": {s['stopped']}" for s in entry.get("stages", []))
        print(f"| {problem} | {point.get('at_most', '-')} | {point['objective']:.6g} | "
              f"{objective:.6g} | {100 * gap:+.3f} % | {used} | {entry['evaluations']} | "
              f"{stages} |")
    print(f"\nworst gap: {100 * worst:+.3f} %")
    return 0


if __name__ == "__main__":
    sys.exit(main())
