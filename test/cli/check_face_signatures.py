#!/usr/bin/python3
# Copyright (c) 2026 The Topological_signatures_3 authors.
# SPDX-License-Identifier: LGPL-3.0-or-later
"""Checks the signature columns of `toposig features --signature-values raw --signature-radii LIST`
against their definition, recomputed here by brute force from `toposig diagrams` of every vertex:
for `global`, the eccentricity and D pair terms of each vertex's vector, for a radius r, the D pair
terms of the vector of min(f_x, r * E) (E: the mean eccentricity of the vertices, see
check_ball_signatures.py), all divided by E and averaged over the 3 vertices of each face.

  check_face_signatures.py MESH.off DIAGRAMS.txt FEATURES.npy LIST D    prints "consistent" or fails"""
import math
import sys

import numpy

from check_ball_signatures import vector
from off_mesh import read_off


def main():
    mesh, diagrams, features, radii, dim = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4].split(","), int(sys.argv[5])
    _, faces = read_off(mesh)
    points = {}
    for line in open(diagrams):
        v, b, d = line.split()
        points.setdefault(int(v), []).append((float(b), float(d)))
    n = len(points)
    faces = numpy.array(faces)
    # The global vectors, once: their first term, the eccentricity, gives the scale.
    whole = numpy.array([vector(points[v], math.inf, dim + 1) for v in range(n)])
    scale = whole[:, 0].mean()
    whole_columns = whole[faces].mean(1) / scale
    columns = []
    for r in radii:
        if r == "global":
            columns.append(whole_columns)
        else:
            per_vertex = numpy.array([vector(points[v], float(r) * scale, dim + 1)[1:] for v in range(n)])
            columns.append(per_vertex[faces].mean(1) / scale)
    want = numpy.hstack(columns)
    got = numpy.load(features)[:, -want.shape[1]:]
    if got.shape != want.shape:
        sys.exit("shape %s, by definition %s" % (got.shape, want.shape))
    worst = numpy.abs(got - want).max()
    if worst > 1e-12:
        sys.exit("largest difference %g from the definition" % worst)
    if any(r != "global" and numpy.array_equal(c, whole_columns[:, 1:]) for r, c in zip(radii, columns)):
        sys.exit("a radius changes no column: the check proves nothing")
    print("consistent")


if __name__ == "__main__":
    main()
