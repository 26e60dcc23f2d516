#!/usr/bin/env bash
# A tuning over 2 MPI ranks writes the tuned.json, table and page of the threaded tuning, byte
# for byte, and a history with the same lines (in the order the jobs finished).
#   tune_mpi_check.sh MPIEXEC CTRLBENCH SUITE WORK_DIR
set -euo pipefail
mpiexec=$1 ctrlbench=$2 suite=$3 work=$4
rm -rf "$work" && mkdir -p "$work"
"$ctrlbench" tune "$suite" --out "$work/threads" --jobs 2 -q > /dev/null
# As root in a container: Open MPI refuses root without these, and 2 ranks on few cores need
# --oversubscribe.
"$mpiexec" --allow-run-as-root --oversubscribe -np 2 \
  "$ctrlbench" tune "$suite" --out "$work/mpi" --mpi --jobs 1 -q > /dev/null
for file in tuned.json comparison.md index.html; do cmp "$work/threads/$file" "$work/mpi/$file"; done
for figure in "$work"/threads/front-*.svg; do  # a budget front's figures, if any
  [ -e "$figure" ] && cmp "$figure" "$work/mpi/$(basename "$figure")"
done
head -n 1 "$work/threads/history.jsonl" | cmp - <(head -n 1 "$work/mpi/history.jsonl")
cmp <(sort "$work/threads/history.jsonl") <(sort "$work/mpi/history.jsonl")
echo "2 MPI ranks: tuned.json, comparison.md and index.html identical to the threaded tuning"
