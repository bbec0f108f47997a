# Copyright (c) 2026 The Topological_signatures_3 authors.
# SPDX-License-Identifier: LGPL-3.0-or-later
"""The Python module against the tool's outputs, independent oracles (SciPy's Dijkstra, a
brute-force bottleneck distance, SPEC's worked examples, GUDHI) and its error paths.
Run by ctest with TOPOSIG_TOOL (the tool), TOPOSIG_DATA (test/data) and PYTHONPATH set."""
import itertools
import os
import signal
import subprocess
import threading

import numpy as np
import pytest
import scipy.optimize
import scipy.sparse
import scipy.sparse.csgraph

import toposig

TOOL = os.environ.get("TOPOSIG_TOOL", "toposig")
DATA = os.environ.get("TOPOSIG_DATA", os.path.join(os.path.dirname(__file__), "..", "data"))
HAND = os.path.join(os.path.dirname(__file__), "..", "..", "examples", "data", "hand.off")
ELEPHANT = os.path.join(DATA, "elephant.off")


def tool(*args):
    subprocess.run([TOOL, *args, "--quiet"], check=True)


@pytest.fixture(scope="module")
def hand():
    return toposig.read_mesh(HAND)


def test_read_mesh_shapes(hand):
    V, F = hand
    assert V.dtype == np.float64 and V.shape == (1197, 3)
    assert F.dtype == np.int64 and F.shape[1] == 3 and F.min() >= 0 and F.max() < 1197


def test_signatures_equal_the_tool_bit_for_bit(tmp_path, hand):
    for mesh, options, kwargs in [(HAND, [], {}), (ELEPHANT, ["--dim", "6", "--ecc", "--no-log"],
                                                   {"dim": 6, "ecc": True, "log": False})]:
        tool("signatures", mesh, "-o", str(tmp_path / "s.npy"), *options)
        expected = np.load(tmp_path / "s.npy")
        got = toposig.signatures(*toposig.read_mesh(mesh), **kwargs)
        assert got.shape == expected.shape and np.array_equal(got, expected)
    V, F = hand
    tool("signatures", HAND, "-o", str(tmp_path / "b.npy"), "--vertices", "3,10-12", "--ball-radius", "0.5")
    got = toposig.signatures(toposig.Mesh(V, F), vertices=[3, 10, 11, 12], ball_radius=0.5)
    assert np.array_equal(got, np.load(tmp_path / "b.npy"))


def test_threads_do_not_change_the_result(hand):
    mesh = toposig.Mesh(*hand)
    one = toposig.signatures(mesh, threads=1)
    assert np.array_equal(one, toposig.signatures(mesh, threads=2))
    d1 = toposig.persistence_diagrams(mesh, vertices=range(0, 1197, 50), threads=1)
    d2 = toposig.persistence_diagrams(mesh, vertices=range(0, 1197, 50), threads=2)
    assert all(np.array_equal(a, b) for a, b in zip(d1, d2))


def test_diagrams_equal_the_tool(tmp_path, hand):
    tool("diagrams", HAND, "--vertices", "0,7,500", "--npy", str(tmp_path / "d"))
    diagrams = toposig.persistence_diagrams(*hand, vertices=[0, 7, 500])
    for vertex, diagram in zip([0, 7, 500], diagrams):
        assert np.array_equal(diagram, np.load(tmp_path / f"d{vertex}.npy"))
    one, saddles, peaks = toposig.persistence_diagram(*hand, 7, return_vertices=True)
    assert np.array_equal(one, diagrams[1])
    assert np.count_nonzero(np.isinf(one[:, 1])) == 1 and saddles[np.isinf(one[:, 1])][0] == -1
    assert saddles.dtype == np.int64 and peaks.shape == (len(one),)
    # The distances are those of the tool's diagrams, bit for bit: each death is the distance
    # at its peak, each finite birth the distance at its saddle; the essential point is born at the farthest vertex.
    f = toposig.geodesic_distances(*hand, 7)
    finite = np.isfinite(one[:, 1])
    assert np.array_equal(f[peaks[finite]], one[finite, 1])
    assert np.array_equal(f[saddles[finite]], one[finite, 0])
    assert one[~finite, 0][0] == f.max() == f[peaks[~finite]][0]  # the farthest vertex


def test_distances_against_scipy(hand):
    V, F = hand
    edges = np.concatenate([F[:, [0, 1]], F[:, [1, 2]], F[:, [2, 0]]])
    edges = np.unique(np.sort(edges, axis=1), axis=0)
    lengths = np.linalg.norm(V[edges[:, 0]] - V[edges[:, 1]], axis=1)
    graph = scipy.sparse.coo_matrix((lengths, (edges[:, 0], edges[:, 1])), shape=(len(V), len(V)))
    expected = scipy.sparse.csgraph.dijkstra(graph, directed=False, indices=[0, 99, 1000])
    got = toposig.geodesic_distances(*hand, [0, 99, 1000])
    assert got.shape == (3, len(V))
    np.testing.assert_allclose(got, expected, rtol=1e-12, atol=0)
    assert np.array_equal(toposig.geodesic_distances(*hand, 99), got[1])
    # The exact geodesics are shorter than the edge paths, longer than straight lines.
    exact = toposig.geodesic_distances(toposig.Mesh(*hand, distance="exact"), 0)
    straight = np.linalg.norm(V - V[0], axis=1)
    assert np.all(exact <= got[0] + 1e-12) and np.all(exact >= straight - 1e-12)


SPEC_EXAMPLES = [
    ([(0, 4), (1, 2), (3, 8)], [2, 0.5, 0.5, 0, 0, 0]),
    ([(3, 8), (1, 2), (0, 4)], [2, 0.5, 0.5, 0, 0, 0]),
    ([(0, 1), (0, 10)], [0.5, 0, 0, 0, 0, 0]),
    ([(0, 4), (1, 2), (3, np.inf)], [2, 0.5, 0.5, 0, 0, 0]),
    ([(0, 6), (1, 3), (2, 9), (0.5, 1)], [3, 1, 1, 0.25, 0.25, 0.25]),
]


@pytest.mark.parametrize("diagram, vector", SPEC_EXAMPLES)
def test_signature_vector_worked_examples(diagram, vector):
    assert np.array_equal(toposig.signature_vector(diagram, dim=6, log=False), vector)


def test_signature_vector_ignores_order_and_transformer():
    rng = np.random.default_rng(1)
    diagrams = []
    for _ in range(50):
        births = rng.uniform(0, 1, 8)
        d = np.column_stack([births, births + rng.exponential(0.3, 8)])
        d[0, 1] = np.inf
        diagrams.append(d)
        assert np.array_equal(toposig.signature_vector(d), toposig.signature_vector(rng.permutation(d)))
    X = toposig.TopologicalSignature(dim=5).fit_transform(diagrams)
    assert X.shape == (50, 5)
    assert np.array_equal(X[3], toposig.signature_vector(diagrams[3], dim=5, log=False))


def brute_force_bottleneck(a, b):
    """Essential points by sorted births; finite ones by a binary search over every candidate
    value with SciPy's assignment as the perfect-matching test."""
    ea, eb = np.sort(a[np.isinf(a[:, 1]), 0]), np.sort(b[np.isinf(b[:, 1]), 0])
    if len(ea) != len(eb):
        return np.inf
    essential = np.max(np.abs(ea - eb)) if len(ea) else 0.0
    fa, fb = a[np.isfinite(a[:, 1])], b[np.isfinite(b[:, 1])]
    na, nb = len(fa), len(fb)
    if na + nb == 0:
        return essential
    cost = np.zeros((na + nb, na + nb))
    inf = np.inf
    cost[:na, :nb] = np.maximum(np.abs(fa[:, None, 0] - fb[None, :, 0]), np.abs(fa[:, None, 1] - fb[None, :, 1]))
    cost[:na, nb:] = inf
    cost[na:, :nb] = inf
    for j in range(nb):
        cost[na + j, j] = (fb[j, 1] - fb[j, 0]) / 2
    for i in range(na):
        cost[i, nb + i] = (fa[i, 1] - fa[i, 0]) / 2
    cost[na:, nb:] = 0
    values = np.unique(cost[np.isfinite(cost)])
    lo, hi = 0, len(values) - 1
    while lo < hi:
        mid = (lo + hi) // 2
        blocked = (cost > values[mid]).astype(float)
        rows, cols = scipy.optimize.linear_sum_assignment(blocked)
        if blocked[rows, cols].sum() == 0:
            hi = mid
        else:
            lo = mid + 1
    return max(essential, values[lo])


def test_bottleneck_against_brute_force_and_gudhi():
    gudhi = pytest.importorskip("gudhi")
    rng = np.random.default_rng(7)
    disagree_with_gudhi = 0
    for trial in range(3000):
        na, nb = rng.integers(0, 6, 2)
        coarse = trial % 2 == 0  # many ties
        def draw(n):
            births = rng.integers(0, 4, n).astype(float) if coarse else rng.uniform(0, 1, n)
            deaths = births + (rng.integers(0, 3, n) if coarse else rng.exponential(0.3, n))
            d = np.column_stack([births, deaths])
            if n and rng.uniform() < 0.3:
                d[0, 1] = np.inf
            return d
        a, b = draw(na), draw(nb)
        expected = brute_force_bottleneck(a, b)
        got = toposig.bottleneck_distance(a, b)
        assert got == expected or (np.isinf(got) and np.isinf(expected)), (a, b, got, expected)
        distance, pairs = toposig.bottleneck_matching(a, b)
        assert distance == got and pairs.dtype == np.int64
        g = gudhi.bottleneck_distance(a, b, 0)
        if not (g == got or (np.isinf(g) and np.isinf(got))):
            # GUDHI's exact distance overestimates on some pairs (SPEC, section 6); never below.
            assert g > got, (a, b, got, g)
            disagree_with_gudhi += 1
    assert disagree_with_gudhi < 3000 * 0.2


def test_errors():
    V, F = toposig.read_mesh(HAND)
    with pytest.raises(OSError, match="cannot open mesh file"):
        toposig.read_mesh(os.path.join(DATA, "no_such_mesh.off"))
    with pytest.raises(ValueError, match="non-finite"):
        W = V.copy()
        W[5, 1] = np.nan
        toposig.Mesh(W, F)
    with pytest.raises(ValueError, match=r"shape \(n, 3\)"):
        toposig.Mesh(V[:, :2], F)
    with pytest.raises(ValueError, match=r"shape \(m, 3\)"):
        toposig.Mesh(V, F[:, :2])
    with pytest.raises(ValueError, match="is not a vertex index"):
        toposig.Mesh(V, F + 1)
    with pytest.raises(ValueError, match="whole vertex indices"):
        toposig.Mesh(V, F + 0.5)
    with pytest.raises(ValueError, match="manifold"):
        toposig.Mesh(V, np.vstack([F, F[:1]]))
    with pytest.raises(ValueError, match="distance must be"):
        toposig.Mesh(V, F, distance="geodesic")
    mesh = toposig.Mesh(V, F)
    with pytest.raises(ValueError, match="out of range"):
        toposig.signatures(mesh, vertices=[0, 1197])
    with pytest.raises(ValueError, match="out of range"):
        toposig.persistence_diagram(mesh, -1)
    with pytest.raises(ValueError, match="dim must be at least 1"):
        toposig.signatures(mesh, vertices=[0], dim=0)
    with pytest.raises(ValueError, match=r"shape \(p, 2\)"):
        toposig.bottleneck_distance(np.zeros((3, 3)), np.zeros((1, 2)))
    with pytest.raises(ValueError):
        toposig.signature_vector([(1, 0)])  # death below birth
    with pytest.raises(TypeError):
        toposig.signatures(V)


def test_ctrl_c_interrupts_a_long_call():
    mesh = toposig.Mesh(*toposig.read_mesh(ELEPHANT), distance="exact")
    timer = threading.Timer(0.5, lambda: os.kill(os.getpid(), signal.SIGINT))
    timer.start()
    try:
        with pytest.raises(KeyboardInterrupt):
            toposig.signatures(mesh, threads=1)
    finally:
        timer.cancel()


def moved_copy(V, F, seed):
    """The mesh turned, scaled, moved and renumbered: its vertices, faces and the truth
    (vertex i of the original is vertex truth[i] of the copy)."""
    rng = np.random.default_rng(seed)
    angle = 0.7
    R = np.array([[np.cos(angle), -np.sin(angle), 0], [np.sin(angle), np.cos(angle), 0], [0, 0, 1]])
    truth = rng.permutation(len(V))
    W = np.empty_like(V)
    W[truth] = 2.0 * V @ R.T + [1.0, -2.0, 0.5]
    return W, truth[F], truth


def test_match_recovers_a_moved_renumbered_copy(hand):
    V, F = hand
    W, G, truth = moved_copy(V, F, 3)
    image = toposig.match((V, F), (W, G))
    assert image.dtype == np.int64 and image.shape == (len(V),)
    assert np.mean(image == truth) > 0.9
    # The quality of the chosen map, and its candidates: a near-isometry covers
    # the target; one candidate without the comparison, the same map.
    again, quality = toposig.match((V, F), (W, G), return_quality=True)
    assert (again == image).all()
    assert quality["coverage"] > 0.9 and 0 <= quality["distortion"] < 0.01
    names = [c["name"] for c in quality["candidates"]]
    assert names[:2] == ["signature", "no signature"] and quality["chosen"] in names
    single, alone = toposig.match((V, F), (W, G), compare_candidates=False, return_quality=True)
    assert [c["name"] for c in alone["candidates"]] == ["as given"]
    assert np.mean(single == truth) > 0.9
    # The candidates compared on 40 functions, the chosen one refined on to 120.
    screened, compared = toposig.match((V, F), (W, G), candidate_basis_size=40, return_quality=True)
    assert np.mean(screened == truth) > 0.9 and compared["chosen"] in names
    with pytest.raises(ValueError, match="candidate_basis_size"):
        toposig.match((V, F), (W, G), candidate_basis_size=5)
    # Two different shapes: a distorted map that covers less of its target.
    _, failed = toposig.match((V, F), toposig.read_mesh(ELEPHANT), return_quality=True)
    assert failed["distortion"] > 10 * quality["distortion"] and failed["coverage"] < quality["coverage"]


def test_labeler_round_trip(tmp_path):
    V, F = toposig.read_mesh(ELEPHANT)
    axis = np.argmax(np.ptp(V, axis=0))
    t = (V[F, axis].mean(axis=1) - V[:, axis].min()) / np.ptp(V[:, axis])
    labels = np.where(t < 0.4, 0, np.where(t < 0.7, 1, 2))
    labeler = toposig.train_labeler([(V, F)], [labels], trees=20, smoothness=0.1)
    assert labeler.label_count == 3
    W, G, truth = moved_copy(V, F, 5)
    found = labeler.label((W, G))  # faces in the same order: G is F renumbered
    assert found.shape == (len(F),) and np.mean(found == labels) > 0.9
    labeler.save(str(tmp_path / "model.txt"))
    again = toposig.Labeler.load(str(tmp_path / "model.txt"))
    assert np.array_equal(again.label((W, G)), found)
    data = open(tmp_path / "model.txt", "rb").read()
    open(tmp_path / "cut.txt", "wb").write(data[: len(data) // 2])
    with pytest.raises(ValueError):
        toposig.Labeler.load(str(tmp_path / "cut.txt"))
    with pytest.raises(OSError):
        toposig.Labeler.load(str(tmp_path / "none.txt"))
    with pytest.raises(ValueError, match="one label per face"):
        toposig.train_labeler([(V, F)], [labels[:-1]])
    with pytest.raises(ValueError, match="classifier must be"):
        toposig.train_labeler([(V, F)], [labels], classifier="svm")
