#!/usr/bin/env bash
# Tunes a plugin's controller and reads its origin from tuned.json: the plugin's file name, the
# SHA-256 of its bytes (as coreutils computes it) and a build fingerprint; a built-in
# controller of the same section says "built-in".
# Usage: tuned_origin_check.sh CTRLBENCH PLUGIN OUT
set -u
ctrlbench=$1 plugin=$2 out=$3
mkdir -p "$out"
cat > "$out/suite.json" <<JSON
{"name": "plugin-origin",
 "defaults": {"plant": {"type": "two-link-arm"}, "reference": {"type": "paper"}, "horizon": 0.5,
              "integrator": {"type": "rk4", "dt": 1e-3}, "log_period": 1e-2,
              "metrics": {"steady_window_start": 0.25},
              "controller": {"type": "pd"}, "initial_state": {"q": [1, 1]}},
 "sweeps": [
  {"id": "train", "grid": [{"path": "controller.type", "values": ["super-twisting", "pd"]}],
   "random": {"count": 1, "seed": 1, "axes": [{"path": "initial_state.q", "distribution": "uniform", "low": 0.9, "high": 1.1, "apply": "scale"}]}},
  {"id": "test", "grid": [{"path": "controller.type", "values": ["super-twisting", "pd"]}],
   "random": {"count": 1, "seed": 2, "axes": [{"path": "initial_state.q", "distribution": "uniform", "low": 0.9, "high": 1.1, "apply": "scale"}]}}],
 "tuning": {"training": "train", "test": "test",
  "controllers": {"super-twisting": [{"name": "lambda", "low": 1, "high": 10}],
                  "pd": [{"name": "kp", "low": 10, "high": 100}]},
  "objective": {"metric": "itae"}, "budget": [],
  "optimizer": {"global_evaluations": 3, "local_evaluations": 2}}}
JSON
"$ctrlbench" tune "$out/suite.json" --plugin "$plugin" --out "$out/tuned" --force -q \
  || { echo "FAIL: tune exited $?"; exit 1; }
expected=$(sha256sum "$plugin" | cut -d' ' -f1)
python3 - "$out/tuned/tuned.json" "$expected" "$(basename "$plugin")" <<'PY'
import json, sys
tuned, sha, name = json.load(open(sys.argv[1])), sys.argv[2], sys.argv[3]
entries = {c["type"]: c for c in tuned["sections"][0]["controllers"]}
origin = entries["super-twisting"]["origin"]
assert origin["kind"] == "plugin", origin
assert origin["sha256"] == sha, (origin["sha256"], sha)
assert origin["file"] == name, origin
assert origin["fingerprint"], origin
assert entries["pd"]["origin"] == {"kind": "built-in"}, entries["pd"]["origin"]
search = tuned["sections"][0]["search"]
assert search["super-twisting"] == [{"name": "lambda", "low": 1.0, "high": 10.0,
                                      "scale": "linear", "unit": "1/s"}], search
print("ok: the plugin's origin is its file, SHA-256 and fingerprint; pd is built in")
PY
