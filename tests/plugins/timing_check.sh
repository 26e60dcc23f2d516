#!/usr/bin/env bash
# `ctrlbench timing` against updates of known cost and behaviour:
# - a plugin that busy-waits 2 us per update: a median of at least 2000 ns, a verdict that fits
#   1 kHz and does not fit 1 MHz (a period of 1000 ns is shorter than the wait);
# - a plugin that allocates once per update: 5 passes over 11 recorded states (0.1 s logged every
#   0.01 s) are 55 timed updates and 55 allocations, and a warning;
# - the same spinning source compiled at -O0: flagged as not optimised by timing and check-plugin;
# - --report adds the timings to report.json, `ctrlbench table` shows them, and a report of
#   another suite is refused with exit 2.
# Usage: timing_check.sh CTRLBENCH SPINNING_SO SPINNING_O0_SO ALLOCATING_SO WORKDIR
set -u
ctrlbench=$1 spinning=$2 unoptimised=$3 allocating=$4 dir=$5
rm -rf "$dir" && mkdir -p "$dir"
fail() { echo "FAIL: $1"; for f in "$dir"/*.out "$dir"/*.err; do echo "--- $f"; cat "$f"; done; exit 1; }
suite() {  # suite FILE CONTROLLER...
  local file=$1; shift
  local runs="" sep=""
  for c in "$@"; do
    runs+="$sep{\"id\": \"$c\", \"controller\": {\"type\": \"$c\"}, \"initial_state\": {\"q\": [1, 1]}}"
    sep=", "
  done
  cat >"$file" <<JSON
{"name": "timed",
 "defaults": {"plant": {"type": "two-link-arm"}, "reference": {"type": "paper"}, "horizon": 0.1,
              "integrator": {"type": "rk4", "dt": 1e-3}, "log_period": 1e-2},
 "runs": [$runs]}
JSON
}
suite "$dir/spin.json" spinning-pd pd
"$ctrlbench" timing "$dir/spin.json" --plugin "$spinning" --passes 5 --json \
  >"$dir/spin.out" 2>"$dir/spin.err" || fail "timing exited $?"
python3 - "$dir/spin.out" <<'PY' || fail "spinning timing"
import json, sys
t = json.load(open(sys.argv[1]))
s, p = t["spinning-pd"], t["pd"]
assert s["updates"] == 55 and p["updates"] == 55, (s["updates"], p["updates"])
assert s["median_ns"] >= 2000, s["median_ns"]
assert s["median_ns"] <= s["p90_ns"] <= s["p99_ns"] <= s["p999_ns"] <= s["max_ns"], s
assert s["verdict"].startswith("fits 1 kHz"), s["verdict"]
assert abs(s["margin"] - 1e6 / s["p999_ns"]) < 1e-6 * s["margin"], s
assert s["allocations"] == 0 and p["allocations"] == 0
assert s["origin"].endswith(".so") and p["origin"] == "built-in" and s["optimized"]
PY
"$ctrlbench" timing "$dir/spin.json" --only spinning-pd --plugin "$spinning" --passes 2 \
  --rate 1000000 >"$dir/fast.out" 2>"$dir/fast.err" || fail "timing --rate exited $?"
grep -q "does not fit 1 MHz" "$dir/fast.out" || fail "a 2 us update fits 1 MHz"

suite "$dir/alloc.json" allocating-pd
"$ctrlbench" timing "$dir/alloc.json" --plugin "$allocating" --passes 5 --json \
  >"$dir/alloc.out" 2>"$dir/alloc.err" || fail "timing exited $?"
python3 -c "import json,sys; t=json.load(open(sys.argv[1]))['allocating-pd']; assert t['allocations'] == 55, t" \
  "$dir/alloc.out" || fail "allocations not 55"
grep -q "warning: allocating-pd: 55 heap allocations in compute()" "$dir/alloc.err" ||
  fail "no allocation warning"

"$ctrlbench" timing "$dir/spin.json" --only spinning-pd --plugin "$unoptimised" --passes 1 \
  >"$dir/o0.out" 2>"$dir/o0.err" || fail "timing exited $?"
grep -q "was compiled without optimisation" "$dir/o0.err" || fail "timing did not flag -O0"
"$ctrlbench" check-plugin "$unoptimised" >"$dir/check.out" 2>&1 || fail "check-plugin failed"
grep -q "\[warn\] compiled without optimisation" "$dir/check.out" || fail "check-plugin did not flag -O0"
"$ctrlbench" check-plugin "$spinning" >"$dir/check_optimised.out" 2>&1
if grep -q "\[warn\]" "$dir/check_optimised.out"; then fail "an optimised plugin was flagged"; fi

"$ctrlbench" run "$dir/spin.json" --plugin "$spinning" --out "$dir/report" -q >/dev/null 2>&1 ||
  fail "run failed"
"$ctrlbench" timing "$dir/spin.json" --plugin "$spinning" --passes 2 --report "$dir/report" \
  >"$dir/store.out" 2>"$dir/store.err" || fail "timing --report exited $?"
python3 -c "import json,sys; r=json.load(open(sys.argv[1])); assert set(r['timing']) == {'spinning-pd', 'pd'}, r['timing'].keys()" \
  "$dir/report/report.json" || fail "report.json has no timing"
"$ctrlbench" table "$dir/report/report.json" --rows controllers >"$dir/table.out" 2>&1 ||
  fail "table failed"
grep -q "update median \[ns\]" "$dir/table.out" || fail "no timing column in the table"
"$ctrlbench" timing "$dir/alloc.json" --plugin "$allocating" --passes 1 --report "$dir/report" \
  >"$dir/other.out" 2>"$dir/other.err"
code=$?
[ "$code" -eq 2 ] || fail "a report of another suite: exit $code, expected 2"
grep -q "report is of another suite file" "$dir/other.err" || fail "no message for another suite"
# Without a suite: the controller with its defaults on the paper's scenario, 2 s logged every
# 1 ms: 2001 recorded states per pass.
"$ctrlbench" timing --controller spinning-pd --plugin "$spinning" --passes 1 --json \
  >"$dir/controller.out" 2>"$dir/controller.err" || fail "timing --controller exited $?"
python3 -c "import json,sys; t=json.load(open(sys.argv[1]))['spinning-pd']; assert t['updates'] == 2001 and t['run'] == 'paper-scenario', t" \
  "$dir/controller.out" || fail "--controller did not replay the paper scenario"
"$ctrlbench" timing >"$dir/none.out" 2>"$dir/none.err"
code=$?
[ "$code" -eq 2 ] || fail "no suite and no controller: exit $code, expected 2"
echo "ok: timing measured a 2 us update, 55 allocations, flagged -O0, stored the timings"
