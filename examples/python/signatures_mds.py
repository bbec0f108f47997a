# Copyright (c) 2026 The Topological_signatures_3 authors.
# SPDX-License-Identifier: LGPL-3.0-or-later
"""The signatures of every vertex of a mesh, embedded in the plane by classical MDS and shown on
the mesh (the paper's Figure 7: vertices with similar signatures get similar colours), and the
bottleneck distance between the diagrams of two vertices, next to the stability bound.

usage: python3 signatures_mds.py [MESH [PICTURE.png]]   (default: the hand the package carries)
"""
import os
import sys

import matplotlib
matplotlib.use("Agg")  # no display needed
import matplotlib.pyplot as plt
import numpy as np

import toposig

here = os.path.dirname(os.path.abspath(__file__))
mesh_path = sys.argv[1] if len(sys.argv) > 1 else os.path.join(here, "..", "data", "hand.off")
picture = sys.argv[2] if len(sys.argv) > 2 else "signatures_mds.png"

V, F = toposig.read_mesh(mesh_path)
mesh = toposig.Mesh(V, F)
X = toposig.signatures(mesh, dim=10)  # (vertices, 10)
print(f"{len(X)} signatures of {X.shape[1]} components")

# Classical MDS of the Euclidean distances between signatures: the two leading
# eigenvectors of the doubly centred Gram matrix.
centred = X - X.mean(axis=0)
values, vectors = np.linalg.eigh(centred @ centred.T)
embedding = vectors[:, -2:][:, ::-1] * np.sqrt(np.maximum(values[-2:][::-1], 0))
colour = (embedding - embedding.min(axis=0)) / np.ptp(embedding, axis=0)

figure = plt.figure(figsize=(10, 4.5))
axes = figure.add_subplot(1, 2, 1, projection="3d")
face_colour = colour[F].mean(axis=1)  # per face, from its vertices
rgb = np.column_stack([face_colour[:, 0], 0.35 * np.ones(len(F)), face_colour[:, 1]])
surface = axes.plot_trisurf(V[:, 0], V[:, 1], V[:, 2], triangles=F, linewidth=0, shade=False)
surface.set_facecolor(rgb)
axes.set_box_aspect(np.ptp(V, axis=0))  # the mesh's own proportions
axes.view_init(elev=90, azim=-90)  # looking down the z axis, as toposig render does
axes.set_axis_off()
axes.set_title("signatures, by their MDS coordinates")
plane = figure.add_subplot(1, 2, 2)
plane.scatter(embedding[:, 0], embedding[:, 1], s=4,
              c=np.column_stack([colour[:, 0], 0.35 * np.ones(len(X)), colour[:, 1]]))
plane.set_xlabel("MDS 1")
plane.set_ylabel("MDS 2")
plane.set_title("the vertices in signature space")
figure.tight_layout()
figure.savefig(picture, dpi=100)
print(f"wrote {picture}")

# Two vertices: the bottleneck distance of their log-scaled diagrams bounds the
# difference of their signatures (Theorem 3.2).
a, b = toposig.persistence_diagrams(mesh, vertices=[0, 100])
log_a, log_b = np.log1p(a), np.log1p(b)
d = toposig.bottleneck_distance(log_a, log_b)
gap = np.max(np.abs(X[0] - X[100]))
print(f"bottleneck distance of vertices 0 and 100: {d:.6g}; |X0 - X100|_inf = {gap:.6g} <= 2 d: {gap <= 2 * d}")
