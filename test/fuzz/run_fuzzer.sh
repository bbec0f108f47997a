#!/usr/bin/env bash
# usage: run_fuzzer.sh FUZZER WORK_DIR TEST_DATA_DIR SECONDS
# Seeds a fresh corpus with the hostile files and a few good meshes (the first
# byte of an input picks the format: 0 is OFF), then runs libFuzzer for SECONDS.
set -euo pipefail
fuzzer=$1 work=$2 data=$3 seconds=$4
rm -rf "$work/corpus"
mkdir -p "$work/corpus"
for f in "$data"/bad/* "$data"/tetrahedron.off "$data"/torus_quad.off "$data"/one_vertex.off; do
  { printf '\000'; cat "$f"; } > "$work/corpus/$(basename "$f")"
done
cd "$work"
exec "$fuzzer" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=4096 corpus
