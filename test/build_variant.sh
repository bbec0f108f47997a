#!/usr/bin/env bash
# usage: build_variant.sh SOURCE_DIR BUILD_DIR TARGET [CMAKE_OPTION...]
# Configures and builds one target of the project in a build folder of its own
# (the sanitizer and fuzzer variants), on both cores.
set -euo pipefail
source_dir=$1 build_dir=$2 target=$3
shift 3
cmake -S "$source_dir" -B "$build_dir" "$@"
cmake --build "$build_dir" --target "$target" -j2
