#!/usr/bin/env python3
"""Whether two builds of ctrlbench write the same bytes for the shipped suites.

A refactoring that is not meant to change a number must leave every output of the shipped
suites as it was: reports, CSV time series, tables in every format, web pages and figures. This
runs one build over them and writes the SHA-256 of each output file to a manifest, and compares
two manifests file by file.

    output_identity.py snapshot CTRLBENCH OUT_DIR   # runs, writes OUT_DIR/manifest.json
    output_identity.py compare OLD_DIR NEW_DIR      # exit 1 when a file differs or is missing

The snapshot runs paper, paper-sampled, bound-check, price-of-ts, compare, robots, monte-carlo
and mujoco (when the build has MuJoCo), each with `table` in every format, `html`, and `plot`
(SVG, PDF and PNG); and the committed tunings (benchmarks/tuned/*/tuned.json) through
`table`, `html` and `plot`. The tunings themselves are not run again (their tests do that).
Wall times are not outputs: the manifest leaves out tuning-timing files and the results journals
(in the order the runs finished, which the threads decide; the report made from them is
compared), and hashes every file with the build's commit cut out (listed per file as
`volatile`).
"""
import argparse
import hashlib
import json
import os
import re
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SUITES = ["paper", "paper-sampled", "bound-check", "price-of-ts", "compare", "robots",
          "monte-carlo", "mujoco"]
TABLE_FORMATS = ["markdown", "csv", "latex", "json", "html"]
# What the same sources write differently from build to build: the commit the build was made
# from (a report's provenance, the web page). It is cut out before hashing, and the manifest says
# where.
VOLATILE = [(re.compile(rb'"git_commit": *"[^"]*"'), b'"git_commit": "*"'),
            (re.compile(rb"[0-9a-f]{40}(\+dirty)?"), b"COMMIT")]


def run(command, **kwargs):
    return subprocess.run(command, capture_output=True, text=True, **kwargs)


def digest(path):
    """The file's SHA-256 with the volatile parts cut, and which of them were there."""
    with open(path, "rb") as f:
        data = f.read()
    cut = []
    for pattern, replacement in VOLATILE:
        data, n = pattern.subn(replacement, data)
        if n:
            cut.append(replacement.decode())
    return hashlib.sha256(data).hexdigest(), cut


def snapshot(ctrlbench, out_dir):
    os.makedirs(out_dir, exist_ok=True)
    outputs = {}
    has_mujoco = "built without MuJoCo" not in run([ctrlbench, "list", "plants"]).stdout
    for suite in SUITES:
        if suite == "mujoco" and not has_mujoco:
            continue
        folder = os.path.join(out_dir, suite)
        done = run([ctrlbench, "run", os.path.join(ROOT, "benchmarks", "suites", suite + ".json"),
                    "--out", folder, "--force", "-q", "--jobs", "2"])
        if done.returncode not in (0, 1):  # 1: a run diverged, which some suites show on purpose
            sys.exit(f"{suite}: exit {done.returncode}\n{done.stderr}")
        report = os.path.join(folder, "report.json")
        for fmt in TABLE_FORMATS:
            table = run([ctrlbench, "table", report, "--format", fmt])
            outputs[f"{suite}/table.{fmt}"] = hashlib.sha256(table.stdout.encode()).hexdigest()
        run([ctrlbench, "html", report])
        plotted = run([ctrlbench, "plot", report, "--out", os.path.join(folder, "figures")])
        if plotted.returncode != 0:
            sys.exit(f"{suite}: plot exit {plotted.returncode}\n{plotted.stderr}")
    for tuned in sorted(os.listdir(os.path.join(ROOT, "benchmarks", "tuned"))):
        source = os.path.join(ROOT, "benchmarks", "tuned", tuned, "tuned.json")
        folder = os.path.join(out_dir, "tuned-" + tuned)
        os.makedirs(folder, exist_ok=True)
        for fmt in ["markdown", "html", "latex"]:
            table = run([ctrlbench, "table", source, "--format", fmt])
            outputs[f"tuned-{tuned}/table.{fmt}"] = hashlib.sha256(
                table.stdout.encode()).hexdigest()
        run([ctrlbench, "html", source, "--out", folder])
        run([ctrlbench, "plot", source, "--out", os.path.join(folder, "figures")])
    volatile = {}
    for base, _, files in os.walk(out_dir):
        for name in files:
            path = os.path.join(base, name)
            key = os.path.relpath(path, out_dir)
            # results.jsonl is the journal of the runs in the order they finished, which
            # depends on the threads; the report made from it does not.
            if (name.startswith(".") or name == "manifest.json" or "tuning-timing" in name
                    or name.startswith("results")):
                continue
            outputs[key], cut = digest(path)
            if cut:
                volatile[key] = cut
    with open(os.path.join(out_dir, "manifest.json"), "w") as f:
        json.dump({"outputs": outputs, "volatile": volatile}, f, indent=1, sort_keys=True)
    print(f"{len(outputs)} outputs in {os.path.join(out_dir, 'manifest.json')}")


def compare(old_dir, new_dir):
    def load(d):
        with open(os.path.join(d, "manifest.json")) as f:
            return json.load(f)["outputs"]
    old, new = load(old_dir), load(new_dir)
    different = sorted(k for k in old if k in new and old[k] != new[k])
    missing = sorted(set(old) - set(new))
    added = sorted(set(new) - set(old))
    for k in different:
        print(f"differs: {k}")
    for k in missing:
        print(f"missing: {k}")
    for k in added:
        print(f"new:     {k}")
    same = len(old) - len(different) - len(missing)
    print(f"{same} of {len(old)} outputs identical, {len(different)} differ, "
          f"{len(missing)} missing, {len(added)} new")
    return 1 if different or missing else 0


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="command", required=True)
    s = sub.add_parser("snapshot")
    s.add_argument("ctrlbench")
    s.add_argument("out")
    c = sub.add_parser("compare")
    c.add_argument("old")
    c.add_argument("new")
    args = parser.parse_args()
    if args.command == "snapshot":
        snapshot(os.path.abspath(args.ctrlbench), os.path.abspath(args.out))
        return 0
    return compare(args.old, args.new)


if __name__ == "__main__":
    sys.exit(main())
