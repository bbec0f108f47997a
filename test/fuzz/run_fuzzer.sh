#!/usr/bin/env bash
# usage: run_fuzzer.sh FUZZER WORK_DIR TEST_DATA_DIR SECONDS [SEED]
# Seeds a fresh corpus (WORK_DIR/corpus_FUZZER) with the test files that
# FUZZER reads, hostile and good ones, then runs libFuzzer for SECONDS.  The
# first byte of an input picks the reader: for fuzz_mesh_reader the format (0
# OFF, 1 OBJ, 2 PLY, 3 STL), for fuzz_text_readers the kind of file (0 model, 1 face
# labels, 2 vertex indices, 3 diagram, 4 NPY).  The seed is fixed (1) so that
# the test suite gives the same verdict on every run: a random one once failed
# an unrelated commit on an input it found.  To explore, give SEED 0 (libFuzzer
# then draws one) and a longer time; add what it finds to the hostile files
# once the reader refuses it.
set -euo pipefail
fuzzer=$(realpath "$1") data=$3 seconds=$4 seed=${5:-1}
mkdir -p "$2"
work=$(realpath "$2")
name=$(basename "$fuzzer")
corpus="$work/corpus_$name"
rm -rf "$corpus"
mkdir -p "$corpus"
add() { # add BYTE FILE...
  local byte=$1 f
  shift
  for f in "$@"; do
    { printf "\\$byte"; cat "$f"; } > "$corpus/$byte-$(basename "$f")"
  done
}
case "$name" in
  fuzz_mesh_reader)
    for f in "$data"/bad/* "$data"/tetrahedron.off "$data"/tetrahedron.obj "$data"/torus_quad.off "$data"/one_vertex.off; do
      case "$f" in
        *.obj) add 001 "$f" ;;
        *.ply) add 002 "$f" ;;
        *.stl) add 003 "$f" ;;
        *) add 000 "$f" ;;
      esac
    done ;;
  fuzz_text_readers)
    add 000 "$data"/labeling/*.model
    add 001 "$data"/labeling/*.labels
    add 002 "$data"/labeling/tetrahedron.labels
    add 003 "$data"/diagrams/*
    add 004 "$data"/tetrahedron_signatures.npy ;;
  *)
    echo "run_fuzzer.sh: no seed files for $name" >&2
    exit 2 ;;
esac
cd "$work"
exec "$fuzzer" -seed="$seed" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=4096 "$corpus"
