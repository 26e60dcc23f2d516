#!/usr/bin/env bash
# A document that would not fit in the memory the process may use (here ulimit -v) is refused
# before it is parsed, with exit 1 and "out of memory", never an abort (exit 134): a parse that
# runs out of memory cannot unwind, as the parser's destructor allocates. table, compare, diff
# and html read reports, and run reads suites, through the same reader.
#   memory_limit.sh CTRLBENCH WORK_DIR
set -u
ctrlbench=$1 work=$2
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
# Two million values in 4 MB: up to 496 MiB parsed, more than the 390 MiB allowed below.
python3 -c "import sys; sys.stdout.write('{\"runs\": [' + ','.join(['0'] * 2000000) + ']}')" > big.json
failures=0
check() {
  local what=$1; shift
  local err status
  err=$( (ulimit -v 400000; timeout 60 "$ctrlbench" "$@") 2>&1 >/dev/null)
  status=$?
  if [ "$status" -ne 1 ]; then
    echo "FAIL: $what: exit $status, expected 1: $err"
    failures=$((failures + 1))
  elif ! grep -q "big.json: out of memory: reading this 4000011-byte JSON file takes up to" <<<"$err"; then
    echo "FAIL: $what: message: $err"
    failures=$((failures + 1))
  else
    echo "ok: $what"
  fi
}
check "table" table big.json
check "compare" compare big.json --baseline pd --metric itae
check "diff" diff big.json big.json
check "html" html big.json --out page
check "run" run big.json --out out
[ -e out ] && { echo "FAIL: run: the output folder was made"; failures=$((failures + 1)); }
exit $((failures > 0))
