#!/usr/bin/env bash
# The output folder removed while a suite runs: the records and CSVs written after that reach no
# file anyone can read, so the run must fail (exit 1) and say which output is missing, never
# exit 0.
#   remove_out_while_running.sh CTRLBENCH SUITE WORK_DIR
set -euo pipefail
ctrlbench=$1 suite=$2 work=$3
rm -rf "$work" && mkdir -p "$work"

records() { if [ -f "$1/results.jsonl" ]; then echo $(( $(wc -l < "$1/results.jsonl") - 1 )); else echo 0; fi; }

out="$work/out"
"$ctrlbench" run "$suite" --out "$out" --jobs 1 -q > /dev/null 2> "$work/err" &
pid=$!
# Remove the folder once a few runs are recorded and before the suite finishes.
for _ in $(seq 1 600); do
  [ "$(records "$out")" -ge 3 ] && break
  sleep 0.01
done
rm -rf "$out"
status=0
wait "$pid" || status=$?
cat "$work/err"
if [ ! -e "$out" ] && [ "$status" -eq 0 ]; then
  echo "the suite finished before the folder was removed; the test proves nothing" >&2
  exit 1
fi
[ "$status" -eq 1 ] || { echo "expected exit 1, got $status" >&2; exit 1; }
# Usually found at the end; a CSV write that raced the removal fails at once instead.
grep -Eq "^error: (.*results.jsonl: the journal was removed|cannot record a run)" "$work/err" ||
  { echo "the error does not name the removed output" >&2; exit 1; }
echo "folder removed mid-run: exit 1 with the missing output named"
