// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef TOPOSIG_MESH_BUILDER_H
#define TOPOSIG_MESH_BUILDER_H

#include "Mesh_io.h"

#include <cstddef>
#include <optional>
#include <vector>

namespace toposig {

/// The Surface_mesh of a polygon soup, or nothing if its faces do not form an
/// oriented manifold surface: a directed edge used twice (an edge of more than
/// two faces, or two neighbours of opposite orientations), or a vertex whose
/// faces form more than one fan.  It accepts what CGAL's
/// `is_polygon_soup_a_polygon_mesh()` accepts, and builds the mesh that
/// `Euler::add_face()` would, halfedge for halfedge (same indices, same edge
/// directions), in time linear in the face corners.  Isolated vertices are kept.
/// Preconditions: every face has 3 or more distinct vertices, all below
/// `points.size()`; fewer than 2^31 points and corners.
std::optional<Mesh> oriented_manifold_mesh(const std::vector<Kernel::Point_3>& points,
                                           const std::vector<std::vector<std::size_t> >& faces);

} // namespace toposig

#endif // TOPOSIG_MESH_BUILDER_H
