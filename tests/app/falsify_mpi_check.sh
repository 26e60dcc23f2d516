#!/usr/bin/env bash
# A falsification over 2 MPI ranks writes the falsified.json, table, page and counterexamples of
# the threaded one, byte for byte, and a history with the same lines (in the order the jobs
# finished).
#   falsify_mpi_check.sh MPIEXEC CTRLBENCH SUITE WORK_DIR
set -euo pipefail
mpiexec=$1 ctrlbench=$2 suite=$3 work=$4
rm -rf "$work" && mkdir -p "$work"
"$ctrlbench" falsify "$suite" --out "$work/threads" --jobs 2 -q > /dev/null
# As root in a container: Open MPI refuses root without these, and 2 ranks on few cores need
# --oversubscribe.
"$mpiexec" --allow-run-as-root --oversubscribe -np 2 \
  "$ctrlbench" falsify "$suite" --out "$work/mpi" --mpi --jobs 1 -q > /dev/null
for file in falsified.json falsified.md index.html counterexamples.json; do
  cmp "$work/threads/$file" "$work/mpi/$file"
done
head -n 1 "$work/threads/history.jsonl" | cmp - <(head -n 1 "$work/mpi/history.jsonl")
cmp <(sort "$work/threads/history.jsonl") <(sort "$work/mpi/history.jsonl")
echo "2 MPI ranks: falsified.json, falsified.md, index.html and counterexamples.json identical to the threaded falsification"
