#!/bin/bash
# End-to-end labeling on a small carried mesh: labels carved on elephant.off
# by coordinates (three slabs along the longest axis), a rotated, translated and
# scaled copy of it, `toposig train` on the mesh and the copy, `label` of a
# third, differently moved copy, `evaluate` against the carved labels.  The
# features are invariant under similarities, so the labeling must find the
# slabs again.  Prints "accuracy A rand_index_error R" and fails below
# accuracy 0.85 or above error 0.25.
set -euo pipefail
TOOL=$1 MESH=$2 WORK=$3
mkdir -p "$WORK"
rm -f "$WORK"/*.lab "$WORK"/model "$WORK"/cache/* "$WORK"/seg/* "$WORK"/seg1/* 2>/dev/null || true
# The mesh without its blank and comment lines: then line 2 is the counts.
grep -v -e '^[[:space:]]*$' -e '^#' "$2" > "$WORK/mesh.off"
MESH=$WORK/mesh.off
# Vertices: lines 3 .. 2+V; faces after.  The label of a face: the slab of its
# first vertex along x (the elephant's longest axis), cut at its 40 % and 70 %.
awk -v out="$WORK" '
  NR == 2 { v = $1; f = $2; next }
  NR > 2 && NR <= 2 + v { x[NR - 3] = $1; y[NR - 3] = $2; z[NR - 3] = $3; if (NR == 3 || $1 < lo) lo = $1; if (NR == 3 || $1 > hi) hi = $1; next }
  NR > 2 + v && NF >= 4 { c = (x[$2] + x[$3] + x[$4]) / 3; t = (c - lo) / (hi - lo); print (t < 0.4 ? 0 : (t < 0.7 ? 1 : 2)) > (out "/truth.lab") }
  END {}' "$MESH"
# Two similar copies: rotation about z by 30 or 75 degrees, scaling, translation.
move() {
  awk -v a="$2" -v s="$3" 'NR == 2 { v = $1 } NR > 2 && NR <= 2 + v { c = cos(a); d = sin(a); printf "%.17g %.17g %.17g\n", s * (c * $1 - d * $2) + 1, s * (d * $1 + c * $2) - 2, s * $3 + 0.5; next } { print }' "$MESH" > "$1"
}
move "$WORK/copy1.off" 0.5236 3.0
move "$WORK/copy2.off" 1.309 0.25
"$TOOL" train --output "$WORK/model" --cache "$WORK/cache" --quiet --trees 30 --samples-per-shape 3000 \
  "$MESH" "$WORK/truth.lab" "$WORK/copy1.off" "$WORK/truth.lab"
grep -a -q '^classifier forest$' "$WORK/model"
"$TOOL" label "$WORK/model" "$WORK/copy2.off" --output "$WORK/predicted.lab" --cache "$WORK/cache" --quiet
"$TOOL" evaluate "$WORK/copy2.off" "$WORK/predicted.lab" --truth "$WORK/truth.lab" > "$WORK/evaluation.txt"
accuracy=$(awk '$1 == "accuracy" { print $2 }' "$WORK/evaluation.txt")
error=$(awk '$1 == "rand_index_error" { print $2 }' "$WORK/evaluation.txt")
echo "accuracy $accuracy rand_index_error $error"
awk -v a="$accuracy" -v e="$error" 'BEGIN { exit !(a >= 0.85 && e <= 0.25) }'
# Without the heat kernel signature (by default among the features;
# scale-invariant too: the mesh is scaled to unit area first).
"$TOOL" train --without-hks --output "$WORK/hks.model" --cache "$WORK/cache" --quiet --trees 30 --samples-per-shape 3000 \
  "$MESH" "$WORK/truth.lab" "$WORK/copy1.off" "$WORK/truth.lab"
"$TOOL" label "$WORK/hks.model" "$WORK/copy2.off" --output "$WORK/hks.lab" --cache "$WORK/cache" --quiet
"$TOOL" evaluate "$WORK/copy2.off" "$WORK/hks.lab" --truth "$WORK/truth.lab" | awk '$1 == "accuracy" { print "without hks accuracy " $2; exit !($2 >= 0.85) }'
# The CRF weight chosen against segmentations of the training meshes (here the
# slabs, named as the Princeton benchmark's: NAME_N.seg, or NAME.seg).
mkdir -p "$WORK/seg"
cp "$WORK/truth.lab" "$WORK/seg/mesh_0.seg"
cp "$WORK/truth.lab" "$WORK/seg/copy1.seg"
"$TOOL" train --output "$WORK/seg.model" --cache "$WORK/cache" --trees 30 --samples-per-shape 3000 \
  --smoothness-grid 0,0.5 --segmentations "$WORK/seg" "$MESH" "$WORK/truth.lab" "$WORK/copy1.off" "$WORK/truth.lab" \
  2> "$WORK/seg.log"
# every_error LOG below|above T: every leave-one-out error that train printed
# ("smoothness W:E ... -> W") is below, or above, T.
every_error() {
  awk -v side="$2" -v t="$3" '/smoothness/ { for (i = 4; i < NF - 1; ++i) { split($i, p, ":");
         if (side == "below" ? p[2] >= t : p[2] <= t) bad = 1 }; found = 1 }
       END { exit !(found && !bad) }' "$1"
}
# The leave-one-out errors are measured against the slabs: small.
every_error "$WORK/seg.log" below 0.25
# Against one segment per mesh, the same labels split about 2/3 of the face
# pairs: the errors must say so (the segmentations are read, not the labels).
mkdir -p "$WORK/seg1"
sed 's/.*/0/' "$WORK/truth.lab" > "$WORK/seg1/mesh.seg"
cp "$WORK/seg1/mesh.seg" "$WORK/seg1/copy1.seg"
"$TOOL" train --output "$WORK/seg1.model" --cache "$WORK/cache" --trees 30 --samples-per-shape 3000 \
  --smoothness-grid 0,0.5 --segmentations "$WORK/seg1" "$MESH" "$WORK/truth.lab" "$WORK/copy1.off" "$WORK/truth.lab" \
  2> "$WORK/seg1.log"
every_error "$WORK/seg1.log" above 0.4
"$TOOL" label "$WORK/seg.model" "$WORK/copy2.off" --output "$WORK/seg.lab" --cache "$WORK/cache" --quiet
"$TOOL" evaluate "$WORK/copy2.off" "$WORK/seg.lab" --truth "$WORK/truth.lab" | awk '$1 == "accuracy" { print "segmentations accuracy " $2; exit !($2 >= 0.85) }'
# The kNN baseline runs through the same commands.
"$TOOL" train --classifier knn --output "$WORK/knn.model" --cache "$WORK/cache" --quiet "$MESH" "$WORK/truth.lab"
"$TOOL" label "$WORK/knn.model" "$WORK/copy2.off" --output "$WORK/knn.lab" --cache "$WORK/cache" --quiet
"$TOOL" evaluate "$WORK/copy2.off" "$WORK/knn.lab" --truth "$WORK/truth.lab" | awk '$1 == "accuracy" { print "knn accuracy " $2; exit !($2 >= 0.6) }'
# Boosted trees instead of the default random forest: the same features, CRF
# and model file, its classifier named.
"$TOOL" train --classifier xgboost --rounds 30 --output "$WORK/boosting.model" --cache "$WORK/cache" --quiet \
  --samples-per-shape 3000 "$MESH" "$WORK/truth.lab" "$WORK/copy1.off" "$WORK/truth.lab"
grep -a -q '^classifier xgboost$' "$WORK/boosting.model"
"$TOOL" label "$WORK/boosting.model" "$WORK/copy2.off" --output "$WORK/boosting.lab" --cache "$WORK/cache" --quiet
"$TOOL" evaluate "$WORK/copy2.off" "$WORK/boosting.lab" --truth "$WORK/truth.lab" | awk '$1 == "accuracy" { print "boosting accuracy " $2; exit !($2 >= 0.85) }'
# Local signatures (of geodesic balls of 0.3 times the mean eccentricity)
# instead of the global one: recorded in the model, which label then follows.
"$TOOL" train --signature-radii 0.3 --output "$WORK/local.model" --cache "$WORK/cache" --quiet --trees 30 \
  --samples-per-shape 3000 "$MESH" "$WORK/truth.lab" "$WORK/copy1.off" "$WORK/truth.lab"
grep -a -q '^signature_radii 0.3$' "$WORK/local.model"
grep -a -q '^features .*,sig@0.3_9_q$' "$WORK/local.model"
"$TOOL" label "$WORK/local.model" "$WORK/copy2.off" --output "$WORK/local.lab" --cache "$WORK/cache" --quiet
"$TOOL" evaluate "$WORK/copy2.off" "$WORK/local.lab" --truth "$WORK/truth.lab" | awk '$1 == "accuracy" { print "local accuracy " $2; exit !($2 >= 0.85) }'
# A model whose radii are not those of its feature names, or not radii.
perl -0777 -pe 's/^signature_radii 0.3$/signature_radii global/m' "$WORK/local.model" > "$WORK/global_names.model"
if "$TOOL" label "$WORK/global_names.model" "$WORK/copy2.off" --output "$WORK/never.lab" --cache "$WORK/cache" 2> "$WORK/mismatch.log"; then exit 1; fi
grep -q "the model was trained on other features" "$WORK/mismatch.log"
perl -0777 -pe 's/^signature_radii 0.3$/signature_radii 0,0.3/m' "$WORK/local.model" > "$WORK/zero_radius.model"
if "$TOOL" label "$WORK/zero_radius.model" "$WORK/copy2.off" --output "$WORK/never.lab" 2> "$WORK/zero.log"; then exit 1; fi
grep -q 'malformed model file, signature_radii (.*): "0" is not global nor a number in that range' "$WORK/zero.log"
echo "local model checks passed"
