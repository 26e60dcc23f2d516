#!/usr/bin/env bash
# Instructions per control update, counted by callgrind (repeatable, unlike timings on a shared
# machine). Usage: benchmarks/instructions_per_update.sh [ARM] [CONTROLLER...]
#   ARM: TwoLink (default), Planar3, Puma560, Panda; controllers: all registered by default.
# Needs a build in ./build that is not -DCTRLBENCH_NATIVE=ON (valgrind cannot run AVX-512 code).
set -euo pipefail
build=${BUILD_DIR:-build}
arm=${1:-TwoLink}
shift || true
controllers=("$@")
if [ ${#controllers[@]} -eq 0 ]; then
  mapfile -t controllers < <("$build/ctrlbench" list controllers | awk 'NF {print $1}')
fi
count=20000
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
printf '%-16s %s\n' controller "instructions/update ($arm)"
for name in "${controllers[@]}"; do
  valgrind --tool=callgrind --callgrind-out-file="$out/$name.out" \
    --toggle-collect='ctrlbench::bench::replay_updates*' \
    "$build/benchmarks/ctrlbench_update_replay" "$name" "$arm" "$count" >/dev/null 2>&1
  total=$(awk '/^summary:/ {print $2}' "$out/$name.out")
  printf '%-16s %d\n' "$name" $((total / count))
done
