#!/usr/bin/env bash
# One SIGTERM (or SIGINT) stops the runs in flight at their next log instant: the process exits
# 130 within a second, the stopped run is not recorded, and --resume then writes the report of an
# uninterrupted run, byte for byte.
#   stop_on_sigterm.sh CTRLBENCH WORK_DIR
set -u
ctrlbench=$1 work=$2
rm -rf "$work" && mkdir -p "$work"
fail() { echo "FAIL: $1"; exit 1; }
# A quick run, then a long one (seconds of wall time at dt = 5e-6); the signal comes during the
# long one.
cat > "$work/suite.json" <<JSON
{"defaults": {"controller": {"type": "pd"}, "initial_state": {"q": [1, 1]}, "log_period": 0.01},
 "runs": [{"id": "quick", "horizon": 1, "integrator": {"dt": 0.001}},
          {"id": "long", "horizon": 40, "integrator": {"dt": 5e-6}}]}
JSON
"$ctrlbench" run "$work/suite.json" --out "$work/whole" --jobs 1 -q > /dev/null ||
  fail "the uninterrupted run failed"

for signal in TERM INT; do
  out="$work/stopped-$signal"
  "$ctrlbench" run "$work/suite.json" --out "$out" --jobs 1 -q > /dev/null 2> "$out.err" &
  pid=$!
  sleep 1
  kill -0 "$pid" 2> /dev/null || fail "SIG$signal: the run ended before the signal"
  sent=$(date +%s%N)
  kill -s "$signal" "$pid"
  status=0
  wait "$pid" || status=$?
  elapsed_ms=$(( ($(date +%s%N) - sent) / 1000000 ))
  echo "SIG$signal: exit $status after $elapsed_ms ms"
  [ "$status" -eq 130 ] || fail "SIG$signal: exit $status, expected 130: $(cat "$out.err")"
  [ "$elapsed_ms" -lt 1000 ] || fail "SIG$signal: took $elapsed_ms ms to stop, more than 1 s"
  grep -q "interrupted by a signal: the runs in flight were stopped" "$out.err" ||
    fail "SIG$signal: no line says so: $(cat "$out.err")"
  [ ! -e "$out/report.json" ] || fail "SIG$signal: a report was written"
  records=$(( $(wc -l < "$out/results.jsonl") - 1 ))
  [ "$records" -eq 1 ] || fail "SIG$signal: $records records, expected 1 (the quick run)"
  grep -q '"id":"long"' "$out/results.jsonl" && fail "SIG$signal: the stopped run was recorded"
  "$ctrlbench" run "$work/suite.json" --out "$out" --resume --jobs 1 -q > /dev/null ||
    fail "SIG$signal: --resume failed"
  cmp "$work/whole/report.json" "$out/report.json" ||
    fail "SIG$signal: the resumed report differs from the uninterrupted one"
  echo "SIG$signal: resumed report identical to the uninterrupted one"
done
