#!/usr/bin/env bash
# Every file a command writes goes through the one atomic-write path, and every failure of it is
# a message and an exit code, never an abort:
# - an output path that exists and is not a regular file (a FIFO, a folder, a symbolic link) is
#   refused with exit 2 and left as it is, and a missing parent folder is not created;
# - a write past the file-size limit (ulimit -f, as a full disk would) exits 1 with the system's
#   reason, and the file it was to replace keeps its old bytes, with no temporary file left.
#   output_paths.sh CTRLBENCH WORK_DIR
set -u
ctrlbench=$1 work=$2
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
cat > suite.json <<JSON
{"name": "paths",
 "sweeps": [{"id": "s", "run": {"controller": {"type": "pd"}, "initial_state": {"q": [1, 1]},
   "horizon": 0.2, "log_period": 0.01, "integrator": {"dt": 0.001}},
   "grid": [{"path": "controller.type", "values": ["pd", "pd-plus", "computed-torque"]}],
   "random": {"count": 12, "seed": 3, "axes": [{"path": "initial_state.q",
     "distribution": "uniform", "low": -0.5, "high": 0.5, "apply": "add"}]}}]}
JSON
"$ctrlbench" run suite.json --out sweep -q >/dev/null || { echo "FAIL: the sweep did not run"; exit 1; }
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

# expect CODE PATTERN WHAT -- ARGS...: the exit code and a line of stderr.
expect() {
  local code=$1 pattern=$2 what=$3; shift 4
  local err status
  err=$(timeout 20 "$ctrlbench" "$@" 2>&1 >/dev/null)
  status=$?
  if [ "$status" -ne "$code" ]; then
    fail "$what: exit $status, expected $code: $err"
  elif ! grep -q -- "$pattern" <<<"$err"; then
    fail "$what: message: $err"
  else
    echo "ok: $what"
  fi
}

mkfifo fifo.out
mkdir folder.out
echo "kept" > target.out
ln -s target.out link.out
not_regular="exists and is not a regular file"
for command in "table sweep/report.json" "compare sweep/report.json --baseline pd --metric itae"; do
  # shellcheck disable=SC2086
  set -- $command
  expect 2 "fifo.out: $not_regular (it is a FIFO)" "$1 --out FIFO" -- "$@" --out fifo.out
  [ -p fifo.out ] || fail "$1 --out FIFO: the FIFO was replaced"
  expect 2 "folder.out: $not_regular (it is a directory)" "$1 --out FOLDER" -- "$@" --out folder.out
  [ -d folder.out ] || fail "$1 --out FOLDER: the folder was replaced"
  expect 2 "link.out: $not_regular (it is a symbolic link)" "$1 --out LINK" -- "$@" --out link.out
  [ -L link.out ] && [ "$(cat target.out)" = kept ] || fail "$1 --out LINK: the link or its target changed"
  expect 2 "its folder missing/parent does not exist" "$1 --out MISSING/PARENT/FILE" -- \
    "$@" --out missing/parent/table.out
  [ -e missing ] && fail "$1 --out MISSING/PARENT/FILE: the folder was created"
  echo "old bytes" > small.out
  ( ulimit -f 1
    expect 1 "write failed: .*File too large" "$1 --out past the file-size limit" -- "$@" --out small.out
    exit "$failures" ) || failures=$((failures + 1))
  [ "$(cat small.out)" = "old bytes" ] || fail "$1 past the file-size limit: the old file was lost"
done
( ulimit -f 1
  expect 1 "write failed: .*File too large" "html past the file-size limit" -- html sweep/report.json --out page
  expect 1 "File too large" "run past the file-size limit" -- run suite.json --out limited -q
  exit "$failures" ) || failures=$((failures + 1))
leftovers=$(find . -name '.*.tmp.*')
[ -z "$leftovers" ] || fail "temporary files were left: $leftovers"
exit $((failures > 0))
