#!/usr/bin/python3
# Copyright (c) 2026 The Topological_signatures_3 authors.
# SPDX-License-Identifier: LGPL-3.0-or-later
"""usage: make_moved_copy.py MESH.off OUT_PREFIX

Writes OUT_PREFIX.off, a rigidly moved copy of a triangle OFF mesh with its
vertices in a random (seeded) order, and the ground truth of the map MESH ->
copy in TOSCA's form: OUT_PREFIX.src.vts (1..n) and OUT_PREFIX.tgt.vts (the
1-based index of each vertex in the copy), plus OUT_PREFIX.truth.txt, the map
as `toposig match` writes it."""
import math
import random
import sys

from off_mesh import read_off

points, faces = read_off(sys.argv[1])
n, f = len(points), len(faces)
order = list(range(n))
random.Random(17).shuffle(order)
new_index = [0] * n
for k, old in enumerate(order):
    new_index[old] = k
a, b = 0.9, -0.4
def move(p):
    x, y, z = p
    x, y = math.cos(a) * x - math.sin(a) * y, math.sin(a) * x + math.cos(a) * y
    y, z = math.cos(b) * y - math.sin(b) * z, math.sin(b) * y + math.cos(b) * z
    return (x - 2, y + 1, z + 0.25)
prefix = sys.argv[2]
with open(prefix + ".off", "w") as out:
    out.write("OFF\n%d %d 0\n" % (n, f))
    for old in order:
        out.write("%.17g %.17g %.17g\n" % move(points[old]))
    for face in faces:
        out.write("%d %s\n" % (len(face), " ".join(str(new_index[v]) for v in face)))
with open(prefix + ".src.vts", "w") as out:
    out.write("".join("%d\n" % (i + 1) for i in range(n)))
with open(prefix + ".tgt.vts", "w") as out:
    out.write("".join("%d\n" % (new_index[i] + 1) for i in range(n)))
with open(prefix + ".truth.txt", "w") as out:
    out.write("".join("%d\n" % new_index[i] for i in range(n)))
