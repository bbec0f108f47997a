#!/usr/bin/env python3
"""Independent oracle for toposig: SciPy's Dijkstra distances, GUDHI's persistence
and SPEC section 4's vector written out by brute force (every pair), compared with
`toposig diagrams` and `toposig signatures` on the same base vertices.

usage: gudhi_oracle.py TOPOSIG MESH [MESH ...] [--vertices K] [--seed S] [--tolerance T]

Reads OFF meshes (with or without a COFF colour block and # comments).  Exits
non-zero, with the first disagreement printed, when any value differs by more
than T relative (default 1e-9).
"""
import argparse
import math
import random
import subprocess
import sys

import numpy as np
import gudhi
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import dijkstra


def read_off(path):
    tokens = []
    with open(path) as f:
        for line in f:
            line = line.split('#', 1)[0]
            tokens.extend(line.split())
    header = tokens[0]
    if not header.endswith('OFF'):
        raise ValueError(f'{path}: not an OFF file')
    nv, nf = int(tokens[1]), int(tokens[2])
    pos = 4
    coloured = header.startswith('C')
    points = np.zeros((nv, 3))
    for i in range(nv):
        points[i] = [float(t) for t in tokens[pos:pos + 3]]
        pos += 3
        if coloured:
            pos += 4
    faces = []
    for _ in range(nf):
        k = int(tokens[pos])
        faces.append([int(t) for t in tokens[pos + 1:pos + 1 + k]])
        pos += 1 + k
        # skip an optional face colour: the next token is a face size otherwise
        while len(faces) < nf and pos < len(tokens) and '.' in tokens[pos]:
            pos += 1
    return points, faces


def edge_graph(points, faces):
    edges = set()
    for f in faces:
        for a, b in zip(f, f[1:] + f[:1]):
            edges.add((min(a, b), max(a, b)))
    edges = np.array(sorted(edges))
    lengths = np.linalg.norm(points[edges[:, 0]] - points[edges[:, 1]], axis=1)
    n = len(points)
    graph = coo_matrix((lengths, (edges[:, 0], edges[:, 1])), shape=(n, n)).tocsr()
    return graph, edges


def gudhi_diagram(f, edges):
    """Diagram of the superlevel sets of f (finite values only) in the ball
    convention (f(saddle), f(peak)), from GUDHI's sublevel persistence of -f."""
    st = gudhi.SimplexTree()
    for v, value in enumerate(f):
        if math.isfinite(value):
            st.insert([v], filtration=-value)
    for a, b in edges:
        if math.isfinite(f[a]) and math.isfinite(f[b]):
            st.insert([int(a), int(b)], filtration=max(-f[a], -f[b]))
    st.make_filtration_non_decreasing()
    points = []
    for dim, (birth, death) in st.persistence(homology_coeff_field=2, min_persistence=0):
        if dim != 0:
            continue
        if math.isinf(death):
            points.append((-birth, math.inf))
        else:
            points.append((-death, -birth))
    return sorted(points)


def signature(points, dim, use_log=True):
    def scale(t):
        return t if math.isinf(t) else math.log1p(t)
    pts = [(scale(b), scale(d)) if use_log else (b, d) for b, d in points]
    def to_diag(p):
        return math.inf if math.isinf(p[1]) else (p[1] - p[0]) / 2
    terms = []
    for i in range(len(pts)):
        for j in range(i + 1, len(pts)):
            p, q = pts[i], pts[j]
            if math.isinf(p[1]) and math.isinf(q[1]):
                dist = abs(p[0] - q[0])
            elif math.isinf(p[1]) or math.isinf(q[1]):
                dist = math.inf
            else:
                dist = max(abs(p[0] - q[0]), abs(p[1] - q[1]))
            terms.append(min(dist, to_diag(p), to_diag(q)))
    terms.sort(reverse=True)
    return (terms + [0.0] * dim)[:dim]


def close(a, b, tol):
    if math.isinf(a) or math.isinf(b):
        return a == b
    return abs(a - b) <= tol * max(1.0, abs(a), abs(b))


def run(cmd):
    out = subprocess.run(cmd, check=True, capture_output=True, text=True)
    return out.stdout


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument('toposig')
    ap.add_argument('meshes', nargs='+')
    ap.add_argument('--vertices', type=int, default=20, help='random base vertices per mesh')
    ap.add_argument('--seed', type=int, default=1)
    ap.add_argument('--tolerance', type=float, default=1e-9)
    ap.add_argument('--dim', type=int, default=10)
    args = ap.parse_args()
    rng = random.Random(args.seed)
    checked = 0
    for mesh in args.meshes:
        points, faces = read_off(mesh)
        graph, edges = edge_graph(points, faces)
        n = len(points)
        base = sorted(rng.sample(range(n), min(args.vertices, n)))
        vlist = ','.join(map(str, base))
        ours = {}
        for line in run([args.toposig, 'diagrams', mesh, '--vertices', vlist]).split('\n'):
            if line.strip():
                v, b, d = line.split()
                ours.setdefault(int(v), []).append((float(b), float(d)))
        sig_lines = run([args.toposig, 'signatures', mesh, '--vertices', vlist, '--dim', str(args.dim)]).split('\n')
        sigs = {int(l.split(',')[0]): [float(x) for x in l.split(',')[1:]] for l in sig_lines[1:] if l.strip()}
        dist = dijkstra(graph, directed=False, indices=base)
        for row, v in enumerate(base):
            f = dist[row]
            expected = gudhi_diagram(f, edges)
            got = sorted(ours.get(v, []))
            if len(expected) != len(got):
                sys.exit(f'{mesh} vertex {v}: {len(got)} points, GUDHI gives {len(expected)}')
            for p, q in zip(got, expected):
                if not (close(p[0], q[0], args.tolerance) and close(p[1], q[1], args.tolerance)):
                    sys.exit(f'{mesh} vertex {v}: point {p} differs from GUDHI {q}')
            want = signature(expected, args.dim)
            for k, (a, b) in enumerate(zip(sigs[v], want)):
                if not close(a, b, args.tolerance):
                    sys.exit(f'{mesh} vertex {v}: signature component {k} is {a}, oracle {b}')
            checked += 1
        print(f'{mesh}: {len(base)} base vertices agree with GUDHI + SciPy '
              f'(largest diagram {max(len(x) for x in ours.values())} points)')
    print(f'{checked} passed, 0 failed')


if __name__ == '__main__':
    main()
