#!/usr/bin/env bash
# usage: mpi_runs.sh TOOL MESH signatures|diagrams EXTENSION
# The output of TOOL COMMAND MESH under mpirun with 1, 2 and 3 ranks (small
# chunks, one thread each) against one plain run, byte for byte; then a run on
# 2 ranks with a checkpoint, which a plain run resumes with nothing to compute.
set -euo pipefail
tool=$1 mesh=$2 command=$3 extension=$4
mpirun=(mpirun --allow-run-as-root --oversubscribe)
"$tool" "$command" "$mesh" -o "plain.$extension" --quiet
for ranks in 1 2 3; do
  "${mpirun[@]}" -np "$ranks" "$tool" "$command" "$mesh" -o "ranks$ranks.$extension" --chunk-size 50 --threads 1 --quiet
  cmp "plain.$extension" "ranks$ranks.$extension"
done
"${mpirun[@]}" -np 2 "$tool" "$command" "$mesh" -o "checkpoint.$extension" --checkpoint dir --chunk-size 50 --quiet
cmp "plain.$extension" "checkpoint.$extension"
"$tool" "$command" "$mesh" -o "resumed.$extension" --checkpoint dir --chunk-size 50 2> resumed.log
grep -q ", 0 to compute" resumed.log || { cat resumed.log; exit 1; }
cmp "plain.$extension" "resumed.$extension"
echo "ranks 1 2 3: identical"
