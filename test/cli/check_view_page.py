# Copyright (c) 2026 The Topological_signatures_3 authors.
# SPDX-License-Identifier: LGPL-3.0-or-later
"""Checks a page of `toposig view`: self-contained (no script, style or file loaded from
elsewhere), its data complete and consistent with the mesh, and, when given, equal to the tool's
own outputs: --signatures CSV (of `toposig signatures`), --diagrams TEXT (of `toposig diagrams`,
for a backend whose diagrams the page embeds), --labels FILE, --map FILE."""
import argparse
import base64
import json
import re
import sys

import numpy as np


def array(text, dtype):
    return np.frombuffer(base64.b64decode(text, validate=True), dtype=dtype)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("page")
    parser.add_argument("--vertices", type=int, required=True)
    parser.add_argument("--dim", type=int, default=10)
    parser.add_argument("--signatures")
    parser.add_argument("--diagrams")
    parser.add_argument("--labels")
    parser.add_argument("--map")
    parser.add_argument("--target-vertices", type=int)
    a = parser.parse_args()
    page = open(a.page, encoding="utf-8").read()
    for pattern in (r"<script[^>]*\bsrc=", r"<link\b", r"<img\b", r"<iframe\b", r"@import", r"url\(\s*['\"]?https?:"):
        assert not re.search(pattern, page, re.I), "the page loads something from elsewhere: " + pattern
    assert page.count("</html>") == 1 and page.rstrip().endswith("</html>"), "the page is not whole"
    match = re.search(r'<script id="toposig-data" type="application/json">(.*?)</script>', page, re.S)
    assert match, "no data element"
    data = json.loads(match.group(1))
    assert "THREE.WebGLRenderer" in page or "WebGLRenderer" in page, "three.js is not inlined"

    n = a.vertices
    mesh = data["mesh"]
    assert mesh["vertices"] == n, (mesh["vertices"], n)
    positions = array(mesh["positions"], "<f4")
    assert positions.size == 3 * n and np.isfinite(positions).all()
    triangles = array(mesh["triangles"], "<u4")
    assert triangles.size % 3 == 0 and triangles.size > 0 and triangles.max() < n
    edges, lengths = array(mesh["edges"], "<u4"), array(mesh["edge_lengths"], "<f8")
    assert edges.size == 2 * lengths.size and edges.max() < n and (lengths >= 0).all() and np.isfinite(lengths).all()
    assert data["signature"]["dimension"] == a.dim
    signatures = array(data["signature"]["values"], "<f8").reshape(n, a.dim)

    if a.signatures:
        rows = [line.split(",") for line in open(a.signatures).read().split("\n")[1:] if line]
        expected = np.array([[float(x) for x in row[1:]] for row in rows])
        assert expected.shape == signatures.shape, (expected.shape, signatures.shape)
        assert (expected == signatures).all(), "signatures differ from toposig signatures"
    if a.diagrams:
        offsets, points = array(data["diagrams"]["offsets"], "<u4"), array(data["diagrams"]["points"], "<f8")
        assert offsets.size == n + 1 and offsets[-1] * 2 == points.size
        expected = [[] for _ in range(n)]
        for line in open(a.diagrams):
            v, birth, death = line.split()
            expected[int(v)].append((float(birth), float(death)))
        for v in range(n):
            got = [tuple(p) for p in points[2 * offsets[v]:2 * offsets[v + 1]].reshape(-1, 2)]
            assert sorted(got) == sorted(expected[v]), "vertex %d: %s != %s" % (v, got, expected[v])
    else:
        assert "diagrams" not in data, "a Dijkstra page embeds no diagram: it computes them"
    if a.labels:
        labels = [int(line) for line in open(a.labels) if line.strip()]
        got = array(data["labels"], "<u4")
        assert got.size == triangles.size // 3 and sorted(set(got)) == sorted(set(labels)), (got, labels)
    if a.map:
        target = data["target"]
        assert target["vertices"] == a.target_vertices
        image = array(target["map"], "<u4")
        assert list(image) == [int(line) for line in open(a.map) if line.strip()]
        assert array(target["triangles"], "<u4").max() < a.target_vertices
    print("page ok: %d vertices, %d triangles, %d bytes" % (n, triangles.size // 3, len(page)))


if __name__ == "__main__":
    sys.exit(main())
