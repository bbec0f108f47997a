// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_TOPOLOGICAL_SIGNATURES_3_DISTANCE_BACKENDS_H
#define CGAL_TOPOLOGICAL_SIGNATURES_3_DISTANCE_BACKENDS_H

#include <CGAL/Heat_method_3/Surface_mesh_geodesic_distances_3.h>

namespace CGAL {
namespace Topological_signatures_3 {

/// \ingroup PkgTopologicalSignatures3Backends
/// Shortest paths on the 1-skeleton (SPEC section 1), the default backend: edge
/// weights from the `edge_weight_map` named parameter, the Euclidean edge length
/// by default; any polygonal mesh (a CGAL graph-traits model with vertex points).  Runs Dijkstra
/// with an indexed 4-ary heap on a compact copy of the adjacency made once per
/// mesh (for many base vertices, twelve neighbouring ones per run, sharing
/// one heap); the distances are the same doubles, bit for bit, as those of
/// `Boost_dijkstra_distance` (the tests check it), several times faster.
struct Dijkstra_distance {};

/// \ingroup PkgTopologicalSignatures3Backends
/// The same distances as `Dijkstra_distance`, through
/// `boost::dijkstra_shortest_paths` run on the mesh itself through its graph
/// traits: the reference implementation.
struct Boost_dijkstra_distance {};

/// \ingroup PkgTopologicalSignatures3Backends
/// Exact polyhedral geodesic distances through `CGAL::Surface_mesh_shortest_path`
/// (Xin-Wang / Chen-Han continuous Dijkstra).  Triangle meshes without
/// degenerate faces only.  Expensive: about quadratic per base vertex.
struct Exact_geodesic_distance {};

/// \ingroup PkgTopologicalSignatures3Backends
/// The heat method through `CGAL::Heat_method_3::Surface_mesh_geodesic_distances_3`:
/// the two sparse factorizations are made once per thread (that class is not
/// thread-safe) and reused for every base vertex.  `Mode` is
/// `CGAL::Heat_method_3::Intrinsic_Delaunay` (default, robust to thin triangles)
/// or `CGAL::Heat_method_3::Direct`.  Triangle meshes without degenerate faces
/// and without isolated vertices only (`std::invalid_argument` otherwise); a
/// non-finite value from the solver throws `std::runtime_error`.  An
/// approximation of the geodesic distance.
template <typename Mode = CGAL::Heat_method_3::Intrinsic_Delaunay>
struct Heat_method_distance {};

} // namespace Topological_signatures_3
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIGNATURES_3_DISTANCE_BACKENDS_H
