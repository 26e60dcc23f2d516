#!/usr/bin/env bash
# check-plugin on a library whose first controller throws in compute(), with stdout a pipe: the
# throw is a [FAIL] line, the second controller is still checked, every line reaches the pipe and
# the exit code is 1.
# Usage: check_through_pipe.sh CTRLBENCH PLUGIN
set -u
ctrlbench=$1
plugin=$2
output=$("$ctrlbench" check-plugin "$plugin" 2>&1 | cat; exit "${PIPESTATUS[0]}")
code=$?
fail() { echo "FAIL: $1"; echo "--- output:"; echo "$output"; exit 1; }
[ "$code" -eq 1 ] || fail "exit code $code, expected 1"
grep -q '^throwing-pd:$' <<<"$output" || fail "no header for throwing-pd"
grep -q '\[FAIL\] compute() writes a finite torque.*threw: the update gave up' <<<"$output" ||
  fail "the throwing compute() is not a [FAIL] line"
grep -q '^plain-pd:$' <<<"$output" || fail "the second controller was not checked"
passes=$(sed -n '/^plain-pd:$/,$p' <<<"$output" | grep -c '\[pass\]')
[ "$passes" -ge 5 ] || fail "plain-pd has $passes [pass] lines, expected at least 5"
grep -q 'check(s) failed' <<<"$output" || fail "no summary line"
if grep -q 'terminate called' <<<"$output"; then fail "the process terminated"; fi
echo "check-plugin through a pipe: ok"
