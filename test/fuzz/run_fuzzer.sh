#!/usr/bin/env bash
# usage: run_fuzzer.sh FUZZER WORK_DIR TEST_DATA_DIR SECONDS [SEED]
# Seeds a fresh corpus with the hostile files and a few good meshes (the first
# byte of an input picks the format: 0 is OFF, 2 is PLY), then runs libFuzzer for
# SECONDS.  The seed is fixed (1) so that the test suite gives the same verdict on
# every run: a random one once failed an unrelated commit on an input it found.
# To explore, give SEED 0 (libFuzzer then draws one) and a longer time; add what
# it finds to the hostile files once the reader refuses it.
set -euo pipefail
fuzzer=$1 work=$2 data=$3 seconds=$4 seed=${5:-1}
rm -rf "$work/corpus"
mkdir -p "$work/corpus"
for f in "$data"/bad/* "$data"/tetrahedron.off "$data"/torus_quad.off "$data"/one_vertex.off; do
  case "$f" in
    *.ply) format='\002' ;;
    *.stl) format='\003' ;;
    *) format='\000' ;;
  esac
  { printf "$format"; cat "$f"; } > "$work/corpus/$(basename "$f")"
done
cd "$work"
exec "$fuzzer" -seed="$seed" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=4096 corpus
