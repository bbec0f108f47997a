# Copyright (c) 2026 The Topological_signatures_3 authors.
# SPDX-License-Identifier: LGPL-3.0-or-later
"""The ASCII OFF reader of the test scripts (imported from their folder)."""


def read_off(path):
    """(points, faces) of an ASCII OFF file: lists of (x, y, z) and of vertex
    index lists; `#` comments and line breaks anywhere are allowed."""
    words = [w for line in open(path) for w in line.split("#")[0].split()]
    assert words[0] == "OFF", path + ": not an OFF file"
    n, f = int(words[1]), int(words[2])
    values = words[4:]
    points = [tuple(float(x) for x in values[3 * i:3 * i + 3]) for i in range(n)]
    faces = []
    at = 3 * n
    for _ in range(f):
        k = int(values[at])
        faces.append([int(x) for x in values[at + 1:at + 1 + k]])
        at += 1 + k
    return points, faces
