#!/usr/bin/env python3
"""Figures of a ctrlbench report, as PNG and SVG, with matplotlib.

    python3 reports/plot_report.py REPORT.json --out DIR

Called by `ctrlbench plot` (the web page of `ctrlbench html` draws its own charts); it reads the report and the CSV time series it
points to, and writes, for each group of runs (the runs' "group", or by default the runs that
share plant, reference, disturbance and initial state):
  GROUP-tracking.{png,svg}  tracking error e_i(t): linear, and log10 |e_i| beside it
  GROUP-virtual.{png,svg}   the virtual errors z_i or sliding variables s_i the controllers publish
  GROUP-torque.{png,svg}    applied torque u_i(t)
and, when the runs declare settling bounds and vary their initial error, bound-check.{png,svg}:
settling time against the initial error norm (log x), one series per controller, each declared
bound drawn as a line. For each sweep, given --sweeps, SWEEP-boxplot.{png,svg}: box plots per
group of the sweep's first grouping (by default its grid, so one box per controller), a panel per
metric `ctrlbench plot` read (by default the settling time over the runs that settled, with the
fraction that did under each box, steady RMS error, peak torque, torque energy, and the metric a
tuned objective minimised). When a controller runs at several declared bounds (price-of-ts.json),
price-of-bound.{png,svg}: the declared bound against the worst measured settling time, with the
diagonal, and against the largest peak torque. It prints one line per file written.
"""
import argparse
import csv
import json
import math
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

# One figure column of a two-column paper is about 3.5 in; these figures span the page (7 in)
# and stay readable when scaled to a column.
plt.rcParams.update({"font.size": 8, "axes.titlesize": 8, "legend.fontsize": 7,
                     "lines.linewidth": 1.0, "figure.dpi": 150, "savefig.bbox": "tight",
                     "svg.fonttype": "none"})


def read_series(report_dir, run):
    path = os.path.join(report_dir, run["timeseries"])
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header, data = rows[0], rows[1:]
    columns = {name: [float(r[i]) for r in data] for i, name in enumerate(header)}
    return columns


def groups_of(runs):
    out = {}
    for run in runs:
        if run.get("group"):
            key = run["group"]
        else:
            scenario = {k: run.get(k) for k in ("plant", "reference", "disturbance", "initial_state")}
            key = json.dumps(scenario, sort_keys=True)
        out.setdefault(key, []).append(run)
    named = {}
    for index, (key, members) in enumerate(out.items()):
        name = key if members[0].get("group") else (
            members[0]["id"] if len(members) == 1 else f"scenario-{index + 1}")
        named[re.sub(r"[^A-Za-z0-9._-]", "_", name)] = members
    return named


FORMATS = ("png", "svg")


def save(fig, out_dir, name, written):
    # The same report gives the same files: no date in the metadata, and SVG ids salted by the
    # figure's name (matplotlib salts them at random otherwise), which also keeps them distinct
    # when several SVGs are inlined in one HTML page.
    plt.rcParams["svg.hashsalt"] = name
    metadata_of = {"png": {"Software": None}, "svg": {"Date": None}}
    for ext in FORMATS:
        metadata = metadata_of[ext]
        path = os.path.join(out_dir, f"{name}.{ext}")
        # Written beside, then renamed: a killed process never leaves half a figure.
        partial = os.path.join(out_dir, f".{name}.{ext}.partial")
        fig.savefig(partial, metadata=metadata, format=ext)
        os.replace(partial, path)
        written.append(path)
    plt.close(fig)


def joint_figure(series, runs, column_prefix, ylabel, unit, title, log_panel):
    dof = max(len([c for c in s if re.fullmatch(column_prefix + r"\d+", c)]) for s in series)
    cols = 2 if log_panel else 1
    fig, axes = plt.subplots(dof, cols, figsize=(7.0, 1.6 * dof + 0.6), squeeze=False,
                             sharex=True)
    for run, s in zip(runs, series):
        label = run["id"]
        for i in range(dof):
            name = f"{column_prefix}{i + 1}"
            if name not in s:
                continue
            axes[i][0].plot(s["t"], s[name], label=label)
            if log_panel:
                magnitude = [max(abs(v), 1e-12) for v in s[name]]
                axes[i][1].semilogy(s["t"], magnitude, label=label)
    suffix = f" [{unit}]" if unit else ""
    for i in range(dof):
        axes[i][0].set_ylabel(f"{ylabel}$_{i + 1}${suffix}")
        axes[i][0].grid(True, alpha=0.3)
        if log_panel:
            axes[i][1].set_ylabel(f"|{ylabel}$_{i + 1}$|{suffix}")
            axes[i][1].grid(True, which="both", alpha=0.3)
    for ax in axes[-1]:
        ax.set_xlabel("t [s]")
    handles, labels = axes[0][0].get_legend_handles_labels()
    fig.tight_layout()
    # The legend, titled, sits above the panels, never on the data.
    fig.legend(handles, labels, loc="lower center", bbox_to_anchor=(0.5, 1.0),
               ncol=min(len(labels), 4), frameon=False, title=title, title_fontsize=9)
    return fig


def bound_check_figure(runs):
    # A controller run at several declared bounds has its own figure (price_of_bound_figure).
    several = {c for c, b in declared_bounds_by_controller(runs).items() if len(b) > 1}
    by_controller = {}
    for run in runs:
        if (run.get("controller") or {}).get("type") in several:
            continue
        m = run.get("metrics")
        bound = (run.get("controller") or {}).get("declared_bound") or {}
        if not m or "initial_error" not in m or not m.get("settling_time"):
            continue
        norm = m["initial_error"]["norm"]
        if norm <= 0:
            continue
        ts = m["settling_time"][0]["max"]
        entry = by_controller.setdefault(run["controller"]["type"],
                                         {"x": [], "y": [], "ux": [], "bound": bound.get("seconds"),
                                          "band": m["settling_time"][0]["band"]})
        (entry["x"] if ts is not None else entry["ux"]).append(norm)
        if ts is not None:
            entry["y"].append(ts)
    # A bound check sweeps the initial error over decades; a handful of nearby initial states is
    # not one, and gets no such figure.
    norms = [x for e in by_controller.values() for x in e["x"] + e["ux"]]
    if not norms or max(norms) < 10 * min(norms):
        return None
    fig, ax = plt.subplots(figsize=(7.0, 3.6))
    top = max([max(e["y"]) for e in by_controller.values() if e["y"]] + [
        e["bound"] for e in by_controller.values() if e["bound"]] + [1.0])
    for name, e in by_controller.items():
        line, = ax.semilogx(e["x"], e["y"], "o", markersize=3, label=name, alpha=0.8)
        if e["ux"]:
            ax.semilogx(e["ux"], [1.08 * top] * len(e["ux"]), "x", color=line.get_color(),
                        markersize=5)
        if e["bound"]:
            ax.axhline(e["bound"], color=line.get_color(), linestyle="--", linewidth=0.8)
    band = next(iter(by_controller.values()))["band"]
    ax.set_xlabel(r"initial error norm $\|e(0)\|$ [rad]")
    ax.set_ylabel(f"settling time into {band:g} rad [s]")
    ax.set_ylim(0, 1.15 * top)
    ax.grid(True, which="both", alpha=0.3)
    ax.set_title("measured settling time (markers) against the declared bound (dashed); "
                 "x: did not settle", fontsize=8)
    ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), frameon=False)
    fig.tight_layout()
    return fig


def declared_bounds_by_controller(runs):
    """Per controller type, the distinct declared bounds [s] of its finished runs."""
    bounds = {}
    for run in runs:
        seconds = ((run.get("controller") or {}).get("declared_bound") or {}).get("seconds")
        if seconds is not None:
            bounds.setdefault(run["controller"]["type"], set()).add(seconds)
    return bounds


def median(values):
    ordered = sorted(values)
    n = len(ordered)
    return ordered[n // 2] if n % 2 else 0.5 * (ordered[n // 2 - 1] + ordered[n // 2])


def price_of_bound_figure(runs):
    """Declared bound against what it costs, for each controller run at several bounds: the
    worst measured settling time over its cases (with the diagonal, where the claim is met
    exactly), and the largest peak torque. An unsettled or diverged case puts an x at the top."""
    swept = {c for c, b in declared_bounds_by_controller(runs).items() if len(b) > 1}
    if not swept:
        return None
    points = {}  # controller -> bound -> {"ts": [...], "peak": [...], "failed": n}
    band = None
    for run in runs:
        c = run["controller"]["type"]
        if c not in swept:
            continue
        bound = run["controller"]["declared_bound"]["seconds"]
        entry = points.setdefault(c, {}).setdefault(bound, {"ts": [], "peak": [], "failed": 0})
        m = run.get("metrics")
        if run.get("status") != "ok" or not m:
            entry["failed"] += 1
            continue
        ts = m["settling_time"][0]["max"] if m.get("settling_time") else None
        band = m["settling_time"][0]["band"] if m.get("settling_time") else band
        if ts is None:
            entry["failed"] += 1
        else:
            entry["ts"].append(ts)
        entry["peak"].append(m["peak_torque"]["max"])
    fig, (left, right) = plt.subplots(1, 2, figsize=(7.0, 3.2))
    all_bounds = sorted({b for per in points.values() for b in per})
    top = max([max(e["ts"]) for per in points.values() for e in per.values() if e["ts"]] +
              all_bounds)
    left.plot([0, top], [0, top], color="0.5", linestyle="--", linewidth=0.8,
              label="measured = declared")
    for c in sorted(points):
        per = points[c]
        xs = sorted(per)
        worst = [max(per[b]["ts"]) if per[b]["ts"] else None for b in xs]
        line, = left.plot([x for x, w in zip(xs, worst) if w is not None],
                          [w for w in worst if w is not None], "o-", markersize=3, label=c)
        broken = [x for x in xs if per[x]["failed"] > 0]
        if broken:
            left.plot(broken, [1.08 * top] * len(broken), "x", color=line.get_color(),
                      markersize=5)
        right.semilogy(xs, [max(per[b]["peak"]) if per[b]["peak"] else float("nan") for b in xs],
                       "o-", markersize=3, color=line.get_color(), label=c)
        right.semilogy(xs, [median(per[b]["peak"]) if per[b]["peak"] else float("nan")
                            for b in xs], "o--", markersize=2, color=line.get_color(),
                       linewidth=0.8)
    left.set_xlabel("declared settling bound [s]")
    left.set_ylabel(f"worst measured settling time into {band:g} rad [s]" if band else
                    "worst measured settling time [s]")
    left.set_ylim(0, 1.15 * top)
    left.set_xlim(0, 1.05 * top)
    left.grid(True, alpha=0.3)
    left.set_title("below the diagonal the bound holds (x: unsettled)", fontsize=7)
    left.legend(loc="upper left", frameon=False)
    right.set_xlabel("declared settling bound [s]")
    right.set_ylabel("peak |u| [N m]")
    right.grid(True, which="both", alpha=0.3)
    right.set_title("largest over the cases (solid), median (dashed)", fontsize=7)
    fig.tight_layout()
    return fig


def sweep_figure(sweep):
    """Box plots per group of one sweep, a panel per metric, from the numbers `ctrlbench plot`
    read with the tables' metric columns (reports/sweep_figure_data.hpp)."""
    labels, runs, finished = sweep["groups"], sweep["runs"], sweep["finished"]
    panels = sweep["panels"]
    columns = 2 if len(panels) > 1 else 1
    rows = (len(panels) + columns - 1) // columns
    fig, axes = plt.subplots(rows, columns, figsize=(7.0, 2.6 * rows), squeeze=False)
    for ax in axes.flat[len(panels):]:
        ax.set_visible(False)
    for ax, panel in zip(axes.flat, panels):
        stats, ticks = [], []
        for g, label in enumerate(labels):
            box = panel["boxes"][g]
            nan = float("nan")
            # The box statistics ctrlbench computed (core/analysis/box_summary.hpp), the page's.
            stats.append({"med": box["median"], "q1": box["q1"], "q3": box["q3"],
                          "whislo": box["low_whisker"], "whishi": box["high_whisker"],
                          "fliers": box["outliers"]} if box else
                         {"med": nan, "q1": nan, "q3": nan, "whislo": nan, "whishi": nan,
                          "fliers": []})
            tick = label
            if panel["settling"]:
                tick += f"\n{panel['settled'][g]}/{finished[g]} settled"
            elif finished[g] < runs[g]:
                tick += f"\n{runs[g] - finished[g]} diverged"
            ticks.append(tick)
        ax.bxp(stats, showfliers=True, flierprops={"markersize": 2})
        ax.set_xticks(range(1, len(ticks) + 1))
        ax.set_xticklabels(ticks, rotation=45 if len(ticks) > 4 else 0, ha="right"
                           if len(ticks) > 4 else "center", fontsize=6)
        # A logarithmic axis where the values span more than two decades.
        finite = [v for values in panel["values"] for v in values if v > 0]
        if finite and max(finite) > 100 * min(finite) and all(
                v > 0 for values in panel["values"] for v in values):
            ax.set_yscale("log")
        ax.set_ylabel(panel["label"] + (f" [{panel['unit']}]" if panel["unit"] else ""))
        ax.grid(True, axis="y", which="both", alpha=0.3)
    by = ", ".join(sweep["by"]) or "all runs"
    fig.suptitle(f"sweep {sweep['sweep']} by {by}: box 25-75 %, whiskers to the furthest "
                 f"values within 1.5 IQR, points beyond", fontsize=8)
    fig.tight_layout()
    return fig


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("report")
    parser.add_argument("--out", required=True)
    # The web page inlines the SVGs only: rasterising the PNGs too would double its cost.
    parser.add_argument("--formats", default="png,svg",
                        help="comma-separated, of png and svg (default: both)")
    parser.add_argument("--sweeps", help="the numbers of the sweeps' box plots, as `ctrlbench "
                        "plot` writes them (reports/sweep_figure_data.hpp); without it, no box "
                        "plots are drawn")
    args = parser.parse_args()
    global FORMATS
    FORMATS = tuple(f for f in ("png", "svg") if f in args.formats.split(","))
    if not FORMATS:
        parser.error("--formats: expected png, svg or png,svg")
    with open(args.report) as f:
        report = json.load(f)
    report_dir = os.path.dirname(os.path.abspath(args.report))
    os.makedirs(args.out, exist_ok=True)
    runs = [r for r in report["runs"] if r.get("status") == "ok" and r.get("timeseries")]
    written = []
    for name, members in groups_of(runs).items():
        series = [read_series(report_dir, r) for r in members]
        save(joint_figure(series, members, "e", "e", "rad", f"{name}: tracking error", True),
             args.out, f"{name}-tracking", written)
        for prefix, what in (("z", "virtual error z"), ("s", "sliding variable s")):
            if any(f"{prefix}1" in s for s in series):
                save(joint_figure(series, members, prefix, prefix, "", f"{name}: {what}", True),
                     args.out, f"{name}-virtual" if prefix == "z" else f"{name}-sliding", written)
        save(joint_figure(series, members, "u", "u", "N m", f"{name}: applied torque", False),
             args.out, f"{name}-torque", written)
    fig = bound_check_figure(report["runs"])
    if fig is not None:
        save(fig, args.out, "bound-check", written)
    fig = price_of_bound_figure(report["runs"])
    if fig is not None:
        save(fig, args.out, "price-of-bound", written)
    if args.sweeps:
        with open(args.sweeps) as f:
            for sweep in json.load(f):
                name = re.sub(r"[^A-Za-z0-9._-]", "_", sweep["sweep"])
                save(sweep_figure(sweep), args.out, f"{name}-boxplot", written)
    for path in written:
        print(path)
    return 0


if __name__ == "__main__":
    sys.exit(main())
