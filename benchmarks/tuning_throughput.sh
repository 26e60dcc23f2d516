#!/usr/bin/env bash
# Runs per second while tuning against `ctrlbench run` on the same cases: the training cases of
# benchmarks/suites/fair-compare.json for PD (one run a case), run ten times by `ctrlbench run`, and
# tuned with ten ISRES evaluations (ten runs per training case) without early stopping, both on 2 threads. The
# tuner's rate is its training phase (the training seconds `tune` prints per controller); the
# held-out runs after it are not counted. Three repetitions, side by side: the machine is shared.
# Usage: benchmarks/tuning_throughput.sh   (needs a build in ./build, or BUILD_DIR)
set -euo pipefail
binary=$(realpath "${BUILD_DIR:-build}/ctrlbench")
suite=$(realpath benchmarks/suites/fair-compare.json)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
python3 - "$suite" "$work" <<'PY'
import json, sys
suite = json.load(open(sys.argv[1]))
suite.pop("tuned", None)
# The paper arm's section under the peak-torque budget, and its two sweeps.
suite["tuning"] = suite["tuning"][0]
suite["sweeps"] = suite["sweeps"][:2]
for sweep in suite["sweeps"]:
    sweep["grid"][0]["values"] = ["pd"]
suite["tuning"]["controllers"] = {"pd": suite["tuning"]["controllers"]["pd"]}
suite["tuning"]["early_stopping"] = False
suite["tuning"]["optimizer"] = {"global": "isres", "global_evaluations": 10, "population": 10,
                                "local": "none", "seed": 1}
suite["name"] = "throughput-tune"
json.dump(suite, open(sys.argv[2] + "/tune.json", "w"))
suite.pop("tuning")
suite["sweeps"] = suite["sweeps"][:1]
suite["name"] = "throughput-run"
json.dump(suite, open(sys.argv[2] + "/run.json", "w"))
open(sys.argv[2] + "/cases", "w").write(str(suite["sweeps"][0]["random"]["count"]))
PY
cases=$(cat "$work/cases")
cd "$work"
for repetition in 1 2 3; do
  start=$(date +%s.%N)
  for k in $(seq 10); do
    rm -rf run-out
    "$binary" run run.json --out run-out -q -j 2 > /dev/null
  done
  end=$(date +%s.%N)
  rm -rf tune-out
  line=$("$binary" tune tune.json --out tune-out -j 2 2>&1 > /dev/null | tr '\r' '\n' |
         grep "training runs")
  runs=$(sed -E 's/.* ([0-9]+) training runs.*/\1/' <<< "$line")
  seconds=$(sed -E 's/.*training ([0-9.]+) s.*/\1/' <<< "$line")
  python3 -c "r = 10 * $cases / ($end - $start); t = $runs / $seconds
print(f'repetition $repetition: run {r:.2f} runs/s, tune {t:.2f} runs/s, tune/run {t / r:.2f}')"
done
