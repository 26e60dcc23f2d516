#!/usr/bin/env bash
# Runs limit_echo.json with the limit-echo plugin and reads the peak torques from report.json:
# [7, 3] for the run that declares torque_limit [7, 3], [0, 0] for the run without one.
# Usage: design_limits_check.sh CTRLBENCH PLUGIN SUITE OUT
set -u
"$1" run "$3" --plugin "$2" --out "$4" --force -q || { echo "FAIL: run exited $?"; exit 1; }
python3 - "$4/report.json" <<'PY'
import json, sys
runs = {r["id"]: r for r in json.load(open(sys.argv[1]))["runs"]}
for run_id, expected in (("limited", [7.0, 3.0]), ("free", [0.0, 0.0])):
    peak = runs[run_id]["metrics"]["peak_torque"]["per_joint"]
    assert peak == expected, (run_id, peak, expected)
print("ok: the declared limits reached configure(): [7, 3], and none")
PY
