# Copyright (c) 2026 The Topological_signatures_3 authors.
# SPDX-License-Identifier: LGPL-3.0-or-later
"""Stable topological signatures for points on 3D shapes (Carriere, Oudot, Ovsjanikov, SGP 2015).

The package of the CGAL package Topological_signatures_3, on NumPy arrays, in GUDHI's conventions:
a persistence diagram is a float64 array of shape (p, 2) of (birth, death) pairs, its essential
point with death ``inf``.

A mesh is either a :class:`Mesh` (checked once, with its distance backend) or the two arrays
``V`` (float64, shape (n, 3)) and ``F`` (int64, shape (m, 3), 0-based triangles): every function
that takes a mesh accepts ``f(mesh, ...)`` and ``f(V, F, ...)`` alike.  Vertex indices are
0-based, in the order of ``V``.  Distances are in the units of ``V``.

Errors: an unreadable file raises ``OSError``; a malformed file, a mesh that is not a manifold
surface, a NaN coordinate, an index out of range, an array of the wrong shape or a bad option
raise ``ValueError``; Ctrl-C during a long call raises ``KeyboardInterrupt``.
"""
import functools

import numpy as np

from . import _toposig
from ._toposig import Labeler, Mesh

__all__ = ["Mesh", "read_mesh", "geodesic_distances", "persistence_diagram", "persistence_diagrams",
           "signatures", "signature_vector", "bottleneck_distance", "bottleneck_matching",
           "TopologicalSignature", "match", "train_labeler", "Labeler"]

Mesh.__doc__ = """Mesh(V, F, distance="dijkstra")

A triangle mesh, checked once: ``V`` float64 of shape (n, 3), finite; ``F`` int64 of shape (m, 3),
0-based vertex indices; the faces must form a manifold surface (faces oriented inconsistently
are reoriented).  ``distance`` is the geodesic distance of every function on it: "dijkstra" (the
graph distance along the edges, the default), "exact" (polyhedral geodesics,
CGAL::Surface_mesh_shortest_path) or "heat" (the heat method, CGAL::Heat_method_3)."""


def _takes_mesh(function):
    """``function(mesh, ...)`` also callable as ``function(V, F, ...)``."""
    @functools.wraps(function)
    def wrapper(*args, **kwargs):
        if args and isinstance(args[0], Mesh):
            return function(*args, **kwargs)
        if len(args) < 2:
            raise TypeError(f"{function.__name__}() takes a Mesh, or the arrays V and F, as its first arguments")
        return function(Mesh(args[0], args[1]), *args[2:], **kwargs)
    wrapper.__doc__ = (function.__doc__ or "") + (
        "\n\n    ``mesh``: a :class:`Mesh`, or the arrays ``V`` (n, 3) and ``F`` (m, 3) as the first two"
        "\n    arguments (``f(V, F, ...)``).")
    return wrapper


def read_mesh(path):
    """(V, F) of an OFF, OBJ, PLY or STL file (by extension), read and checked as ``toposig`` reads it:
    V float64 of shape (n, 3), F int64 of shape (m, 3).  Triangle meshes only."""
    return _toposig.read_mesh(str(path))


@_takes_mesh
def geodesic_distances(mesh, sources):
    """The distance from each source to every vertex: shape (n,) for one source (an int), (k, n)
    for k sources; ``inf`` on other connected components."""
    return _toposig.geodesic_distances(mesh, sources)


@_takes_mesh
def persistence_diagram(mesh, vertex, return_vertices=False):
    """The 0-dimensional persistence diagram of the superlevel sets of the distance from ``vertex``:
    float64 of shape (p, 2), (birth, death) in distance units, the essential point
    (eccentricity, inf) included.  With ``return_vertices``, also the saddle and peak vertex of
    each point, int64 of shape (p,) each (-1 for the essential point's saddle)."""
    return _toposig.persistence_diagram(mesh, vertex, bool(return_vertices))


@_takes_mesh
def persistence_diagrams(mesh, vertices=None, threads=0):
    """The diagram of each of ``vertices`` (default: every vertex), as a list of (p, 2) arrays,
    ready for ``gudhi.bottleneck_distance`` or ``gudhi.representations``.  ``threads``: 0 for all cores."""
    return _toposig.persistence_diagrams(mesh, vertices, int(threads))


@_takes_mesh
def signatures(mesh, vertices=None, dim=10, log=True, ecc=False, ball_radius=None, threads=0):
    """The signature of each of ``vertices`` (default: every vertex): float64 of shape (k, dim),
    the same doubles as ``toposig signatures``.  ``log``: the log(1 + t) scaling of the diagram
    (the default); ``ecc``: a leading eccentricity term (it counts in ``dim``); ``ball_radius``:
    the local signatures of the geodesic balls of that radius (in the units of V); ``threads``: 0
    for all cores (the result does not depend on it)."""
    return _toposig.signatures(mesh, vertices, int(dim), bool(log), bool(ecc),
                               None if ball_radius is None else float(ball_radius), int(threads))


def signature_vector(diagram, dim=10, log=True, ecc=False):
    """The signature of any diagram (an array-like of shape (p, 2), GUDHI's included): float64 of
    shape (dim,), sorted decreasingly, padded with zeros.  It does not depend on the order of the
    points, and ``|X - Y|_inf <= 2 d_bottleneck`` (Theorem 3.2, on the log-scaled diagrams)."""
    return _toposig.signature_vector(diagram, int(dim), bool(log), bool(ecc))


def bottleneck_distance(a, b):
    """The exact bottleneck distance of two diagrams (arrays of shape (p, 2), ``inf`` deaths for
    essential points): finite points matched to each other or to the diagonal in the l-infinity
    cost, essential points among themselves by birth; ``inf`` when the numbers of essential points
    differ, as GUDHI's ``bottleneck_distance(a, b, 0)``."""
    return _toposig.bottleneck_distance(a, b)


def bottleneck_matching(a, b):
    """(distance, pairs): the bottleneck distance and an optimal matching, int64 of shape (k, 2),
    each row (index in a, index in b), -1 for the diagonal."""
    return _toposig.bottleneck_matching(a, b)


def _as_mesh(mesh, name):
    """A Mesh, from a Mesh or a (V, F) pair."""
    if isinstance(mesh, Mesh):
        return mesh
    try:
        V, F = mesh
    except (TypeError, ValueError):
        raise TypeError(f"{name} must be a Mesh or a (V, F) pair") from None
    return Mesh(V, F)


def match(source, target, use_signature=True, basis_size=120, functional_map_size=30, zoomout=True,
          compare_candidates=True, return_quality=False, candidate_basis_size=0):
    """A point-to-point map from ``source`` to ``target`` (each a Mesh or a (V, F) pair, triangle
    meshes): int64 of shape (n_source,), the target vertex of each source vertex.  Functional maps
    with the signature (``use_signature``), HKS and WKS as probe functions, on ``basis_size``
    Laplace-Beltrami eigenfunctions, a ``functional_map_size`` map, refined by ZoomOut; with
    ``compare_candidates``, the best of a few candidate maps by their quality without ground truth
    (with and without the signature, a left-right flip), at the cost of one map each;
    ``candidate_basis_size`` K > 0 refines and compares the candidates on K functions only and
    then the chosen one on ``basis_size`` (about half the time, a slightly less accurate choice).  With
    ``return_quality``, returns ``(map, quality)``: a dict of the chosen map's ``distortion``
    (geodesic, over sqrt(area)), ``coverage`` (share of the target's vertices that are images, over
    its largest possible value),
    ``orthogonality`` and ``commutativity`` (residuals of its functional map), the ``chosen``
    candidate's name and the ``candidates`` (a list of such dicts with their ``name``)."""
    return _toposig.match(_as_mesh(source, "source"), _as_mesh(target, "target"), bool(use_signature),
                          int(basis_size), int(functional_map_size), bool(zoomout), bool(compare_candidates),
                          bool(return_quality), int(candidate_basis_size))


def train_labeler(meshes, labels, classifier="forest", use_signature=True, use_hks=True, smoothness=None,
                  trees=100):
    """A face labeler trained on ``meshes`` (Meshes or (V, F) pairs) and their ``labels`` (one int
    array of one label per face, from 0 to 1023, each): per-face features (classical, heat kernel
    signature, topological signature), a classifier ("forest", "xgboost" or "knn"), and the CRF
    weight ``smoothness`` (chosen by leave-one-shape-out when None and there are several meshes).
    Returns a :class:`Labeler`: ``label(mesh)`` gives int64 of shape (m,), ``save(path)`` and
    ``Labeler.load(path)`` keep it in the tool's model file format."""
    meshes = [_as_mesh(m, "meshes[%d]" % k) for k, m in enumerate(meshes)]
    return _toposig.train_labeler(meshes, labels, str(classifier), bool(use_signature), bool(use_hks),
                                  None if smoothness is None else float(smoothness), int(trees))


_label = Labeler.label


def _labeler_label(self, mesh):
    """The label of each face of ``mesh`` (a Mesh or a (V, F) pair): int64 of shape (m,)."""
    return _label(self, _as_mesh(mesh, "mesh"))


_labeler_label.__name__ = _labeler_label.__qualname__ = "label"
Labeler.label = _labeler_label


class TopologicalSignature:
    """The signatures of a list of diagrams, a scikit-learn transformer: ``fit`` does nothing,
    ``transform(diagrams)`` returns float64 of shape (len(diagrams), dim).  A drop-in for
    ``gudhi.representations.TopologicalVector`` (which, in GUDHI 3.7, drops one of the two
    distances to the diagonal of each pair and so depends on the order of the points)."""

    def __init__(self, dim=10, log=False, ecc=False):
        self.dim, self.log, self.ecc = dim, log, ecc

    def get_params(self, deep=True):
        return {"dim": self.dim, "log": self.log, "ecc": self.ecc}

    def set_params(self, **params):
        for key, value in params.items():
            if key not in ("dim", "log", "ecc"):
                raise ValueError(f"TopologicalSignature has no parameter {key!r}")
            setattr(self, key, value)
        return self

    def fit(self, X, y=None):
        return self

    def transform(self, X):
        return np.array([signature_vector(d, self.dim, self.log, self.ecc) for d in X],
                        dtype=np.float64).reshape(len(X), self.dim)

    def fit_transform(self, X, y=None):
        return self.fit(X, y).transform(X)

    def __call__(self, diagram):
        return signature_vector(diagram, self.dim, self.log, self.ecc)
