# Copyright (c) 2026 The Topological_signatures_3 authors.
# SPDX-License-Identifier: LGPL-3.0-or-later
#
# usage: check_signature_quantiles.py MESH.off QUANTILES.npy RAW.npy COLUMNS
# Checks `toposig features` against its definition of the signature quantiles,
# computed here independently with numpy: the last COLUMNS columns of
# QUANTILES.npy (the default) are, per column, the area of the faces whose raw
# value (RAW.npy, --signature-values raw) is smaller plus half the area of
# those of equal value, over the mesh's area; every other column is the same
# in both files.  Prints "quantiles as defined" when all holds.
import sys

import numpy

from off_mesh import read_off

quantiles, raw, columns = numpy.load(sys.argv[2]), numpy.load(sys.argv[3]), int(sys.argv[4])
points, faces = read_off(sys.argv[1])
points, faces, nf = numpy.array(points), numpy.array(faces), len(faces)
assert faces.shape == (nf, 3), "triangles only"
a, b, c = (points[faces[:, k]] for k in (0, 1, 2))
area = numpy.linalg.norm(numpy.cross(b - a, c - a), axis=1) / 2

assert quantiles.shape == raw.shape == (nf, raw.shape[1]), (quantiles.shape, raw.shape)
assert numpy.array_equal(quantiles[:, :-columns], raw[:, :-columns])
for j in range(raw.shape[1] - columns, raw.shape[1]):
    values = raw[:, j]
    distinct, group = numpy.unique(values, return_inverse=True)
    assert len(distinct) > nf // 2, "column %d: too few distinct values to test" % j
    tied = numpy.bincount(group, weights=area)
    below = numpy.concatenate([[0.], numpy.cumsum(tied)[:-1]])
    expected = (below[group] + tied[group] / 2) / area.sum()
    assert abs(quantiles[:, j] - expected).max() < 1e-9, (j, abs(quantiles[:, j] - expected).max())
print("quantiles as defined")
