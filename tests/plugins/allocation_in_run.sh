#!/usr/bin/env bash
# A plugin controller that allocates once per compute() call, run by `ctrlbench run`: the run
# still completes, stderr warns, and report.json counts every allocation. The count is known in
# closed form: RK4 calls compute() 4 times per step and once more per log sample, so a 0.1 s run
# at dt = 1e-3 s logged every 1e-2 s calls it 4 * 100 + 11 = 411 times, and allocates 411 times.
# Usage: allocation_in_run.sh CTRLBENCH PLUGIN WORKDIR
set -u
ctrlbench=$1
plugin=$2
dir=$3
rm -rf "$dir" && mkdir -p "$dir"
cat >"$dir/suite.json" <<JSON
{"name": "allocating", "plugins": ["$plugin"],
 "defaults": {"plant": {"type": "two-link-arm"}, "reference": {"type": "paper"}, "horizon": 0.1,
              "integrator": {"type": "rk4", "dt": 1e-3}, "log_period": 1e-2},
 "runs": [{"id": "alloc", "controller": {"type": "allocating-pd"},
           "initial_state": {"q": [1, 1]}},
          {"id": "clean", "controller": {"type": "pd"}, "initial_state": {"q": [1, 1]}}]}
JSON
fail() { echo "FAIL: $1"; echo "--- stderr:"; cat "$dir/err"; exit 1; }
"$ctrlbench" run "$dir/suite.json" --out "$dir/out" --allow-suite-plugins >"$dir/log" 2>"$dir/err"
code=$?
[ "$code" -eq 0 ] || fail "exit code $code, expected 0"
grep -q "warning: alloc: controller 'allocating-pd' allocated heap memory 411 times in compute()" \
  "$dir/err" || fail "no warning line with 411 allocations"
if grep -q "warning: clean" "$dir/err"; then fail "the built-in pd was reported as allocating"; fi
python3 - "$dir/out/report.json" <<'PY' || exit 1
import json, sys
runs = {r["id"]: r for r in json.load(open(sys.argv[1]))["runs"]}
assert runs["alloc"]["statistics"]["controller_allocations"] == 411, runs["alloc"]["statistics"]
assert runs["clean"]["statistics"]["controller_allocations"] == 0, runs["clean"]["statistics"]
PY
echo "ok: 411 allocations counted and warned, 0 for the built-in pd"
