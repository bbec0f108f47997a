# Copyright (c) 2026 The Topological_signatures_3 authors.
# SPDX-License-Identifier: LGPL-3.0-or-later
"""Writes an OFF mesh with vertices of valence N: `bicone` (two apexes joined to a
ring of N vertices, closed, genus 0) or `fan` (N - 1 triangles around vertex 0,
which lies on the boundary).  usage: make_fan.py bicone|fan N OUT.off"""
import math
import sys

kind, n, out = sys.argv[1], int(sys.argv[2]), sys.argv[3]
ring = [(math.cos(2 * math.pi * i / n), math.sin(2 * math.pi * i / n), 0.0) for i in range(n)]
if kind == "bicone":
    points = [(0.0, 0.0, 1.0), (0.0, 0.0, -1.0)] + ring
    faces = [(0, 2 + i, 2 + (i + 1) % n) for i in range(n)] + [(1, 2 + (i + 1) % n, 2 + i) for i in range(n)]
else:
    points = [(0.0, 0.0, 0.0)] + ring
    faces = [(0, 1 + i, 2 + i) for i in range(n - 1)]
with open(out, "w") as f:
    f.write("OFF\n%d %d 0\n" % (len(points), len(faces)))
    f.writelines("%.17g %.17g %.17g\n" % p for p in points)
    f.writelines("3 %d %d %d\n" % t for t in faces)
