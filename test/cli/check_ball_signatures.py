#!/usr/bin/python3
# Copyright (c) 2026 The Topological_signatures_3 authors.
# SPDX-License-Identifier: LGPL-3.0-or-later
"""Checks `toposig signatures --ball-radius R --no-log --ecc` against its definition, recomputed here
by brute force from `toposig diagrams`: the vector of the diagram of min(f_x, R) (SPEC section 4 on
the points whose saddle is below R, their peak clipped to R, the essential point's maximum too).

  check_ball_signatures.py DIAGRAMS.txt SIGNATURES.csv R [relative]    prints "consistent" or fails

With `relative`, the radius is R times the mean eccentricity of the diagrams' vertices (that of
`--relative-ball-radius R`)."""
import math
import sys


def vector(points, radius, dim):
    inf = math.inf
    kept = []
    for birth, death in points:
        if death != inf and birth >= radius:
            continue
        kept.append((min(birth, radius), death if death == inf else min(death, radius)))
    eccentricity = max((b for b, d in kept if d == inf), default=0.)
    diagonal = [inf if d == inf else (d - b) / 2 for b, d in kept]
    terms = []
    for i in range(len(kept)):
        for j in range(i + 1, len(kept)):
            (bp, dp), (bq, dq) = kept[i], kept[j]
            if dp == inf and dq == inf:
                far = abs(bp - bq)
            elif dp == inf or dq == inf:
                far = inf
            else:
                far = max(abs(bp - bq), abs(dp - dq))
            terms.append(min(far, diagonal[i], diagonal[j]))
    terms.sort(reverse=True)
    return [eccentricity] + (terms + [0.] * dim)[:dim - 1]


def main():
    diagrams, signatures, radius = sys.argv[1], sys.argv[2], float(sys.argv[3])
    points = {}
    for line in open(diagrams):
        v, b, d = line.split()
        points.setdefault(int(v), []).append((float(b), float(d)))
    if sys.argv[4:] == ["relative"]:
        eccentricities = [max(b for b, d in p if d == math.inf) for p in points.values()]
        radius *= sum(eccentricities) / len(eccentricities)
    rows = [line.strip().split(",") for line in open(signatures)][1:]
    if not rows or len(rows) != len(points):
        sys.exit("%d signatures for %d diagrams" % (len(rows), len(points)))
    changed = 0
    for row in rows:
        got = [float(x) for x in row[1:]]
        want = vector(points[int(row[0])], radius, len(got))
        if any(abs(a - b) > 1e-12 * max(1., abs(b)) for a, b in zip(got, want)):
            sys.exit("vertex %s: %s, by definition %s" % (row[0], got, want))
        changed += want != vector(points[int(row[0])], math.inf, len(got))
    if changed == 0:
        sys.exit("the radius changes no signature: the check proves nothing")
    print("consistent")


if __name__ == "__main__":
    main()
