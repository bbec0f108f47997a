#!/usr/bin/python3
# Copyright (c) 2026 The Topological_signatures_3 authors.
# SPDX-License-Identifier: LGPL-3.0-or-later
"""usage: make_moved_copy.py MESH.off OUT_PREFIX [--reflect] [--jitter S]

Writes OUT_PREFIX.off, a rigidly moved copy of a triangle OFF mesh with its
vertices in a random (seeded) order, and the ground truth of the map MESH ->
copy in TOSCA's form: OUT_PREFIX.src.vts (1..n) and OUT_PREFIX.tgt.vts (the
1-based index of each vertex in the copy), plus OUT_PREFIX.truth.txt, the map
as `toposig match` writes it.  --reflect mirrors the mesh first (x -> -x, the
faces turned to keep their orientation); --jitter S moves each vertex by a
seeded Gaussian of S times the mean edge length in each coordinate."""
import argparse
import math
import random

from off_mesh import read_off

parser = argparse.ArgumentParser()
parser.add_argument("mesh")
parser.add_argument("prefix")
parser.add_argument("--reflect", action="store_true")
parser.add_argument("--jitter", type=float, default=0.0)
args = parser.parse_args()
points, faces = read_off(args.mesh)
if args.reflect:
    points = [(-x, y, z) for x, y, z in points]
    faces = [list(reversed(face)) for face in faces]
if args.jitter > 0:
    edges = [(face[i], face[(i + 1) % len(face)]) for face in faces for i in range(len(face))]
    mean_edge = sum(math.dist(points[u], points[v]) for u, v in edges) / len(edges)
    noise = random.Random(23)
    points = [tuple(c + noise.gauss(0, args.jitter * mean_edge) for c in p) for p in points]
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
prefix = args.prefix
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
