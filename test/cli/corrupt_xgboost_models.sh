#!/bin/bash
# usage: corrupt_xgboost_models.sh TOOL MESH WORK_DIR
# Trains a boosted XGBoost model on MESH (labels: face index modulo 3, so that the
# trees split), then labels MESH with version 2 copies of it (no checksum)
# corrupted as make_version_2_model.py says: parent, categories, char-marker.
# Each must be refused by toposig's check of the payload (XGBoost 1.7 would
# crash on the first two, write out of its output on the third).  Prints the
# message of each, and fails if one is accepted or ends by a signal.
set -uo pipefail
TOOL=$1 MESH=$2 WORK=$3
mkdir -p "$WORK"
faces=$("$TOOL" info "$MESH" | awk '$1 == "faces:" { print $2 }')
awk -v n="$faces" 'BEGIN { for (i = 0; i < n; ++i) print i % 3 }' > "$WORK/modulo.lab"
"$TOOL" train --output "$WORK/model4" --classifier xgboost --without-signature --rounds 2 --samples-per-shape 1000 --quiet \
  "$MESH" "$WORK/modulo.lab" || exit 1
for corruption in parent categories char-marker; do
  /usr/bin/python3 "$(dirname "$0")/make_version_2_model.py" "$WORK/model4" "$WORK/$corruption.model" $corruption || exit 1
  "$TOOL" label "$WORK/$corruption.model" "$MESH" --output "$WORK/never.lab" --quiet 2> "$WORK/$corruption.txt"
  status=$?
  echo "$corruption: status $status: $(cat "$WORK/$corruption.txt")"
  if [ $status -eq 0 ] || [ $status -ge 128 ]; then exit 1; fi
done
