#!/usr/bin/env python3
"""usage: check_diagram_npy.py TEXT PREFIX VERTEX...
Checks that PREFIX<vertex>.npy holds, for each vertex, exactly the points that
the text output of `toposig diagrams` lists for it; prints "npy ok"."""
import sys
import numpy as np

text, prefix, vertices = sys.argv[1], sys.argv[2], [int(v) for v in sys.argv[3:]]
table = np.loadtxt(text, ndmin=2)
for v in vertices:
    points = np.load(f'{prefix}{v}.npy')
    expected = table[table[:, 0] == v][:, 1:]
    if points.dtype != np.float64 or points.shape != expected.shape or not np.array_equal(points, expected):
        sys.exit(f'vertex {v}: the npy file differs from the text output')
print('npy ok')
