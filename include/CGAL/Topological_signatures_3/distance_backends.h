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
/// O((n + E) log n) per base vertex; for a base vertex computed alone, the
/// settle order gives the filtration order without a sort when no two distances
/// are equal.  The only backend, with `Boost_dijkstra_distance`, for polygonal
/// faces, degenerate faces or user weights.  With Euclidean
/// edge lengths, graph distances are never below the polyhedral geodesic
/// distance, and exceed it where shortest paths would cross faces.
struct Dijkstra_distance {};

/// \ingroup PkgTopologicalSignatures3Backends
/// The same distances as `Dijkstra_distance`, through
/// `boost::dijkstra_shortest_paths` run on the mesh itself through its graph
/// traits: the reference implementation, slower.  Without `edge_weight_map`, the
/// Euclidean lengths are first stored in a dynamic edge property (O(E)); the
/// filtration order is always sorted (the settle order is not used).
struct Boost_dijkstra_distance {};

/// \ingroup PkgTopologicalSignatures3Backends
/// Exact polyhedral geodesic distances through `CGAL::Surface_mesh_shortest_path`
/// (Xin-Wang / Chen-Han continuous Dijkstra).  Triangle meshes without
/// degenerate faces only.  Expensive: a sequence tree per base vertex, about
/// quadratic in the worst case, then `n` distance queries (the paper found the
/// gain over graph distances not significant in practice).  The vertices for
/// which `CGAL::Surface_mesh_shortest_path` returns a negative distance (other
/// components) get `+infinity`; a base vertex on no face gets 0 and all others
/// `+infinity`.  It reads the `halfedge_index_map` and `face_index_map` named
/// parameters and ignores `edge_weight_map`.
struct Exact_geodesic_distance {};

/// \ingroup PkgTopologicalSignatures3Backends
/// The heat method through `CGAL::Heat_method_3::Surface_mesh_geodesic_distances_3`:
/// the two sparse factorizations are made once per thread (that class is not
/// thread-safe) and reused for every base vertex.  `Mode` is
/// `CGAL::Heat_method_3::Intrinsic_Delaunay` (default, robust to thin triangles)
/// or `CGAL::Heat_method_3::Direct`.  Triangle meshes without degenerate faces
/// and without isolated vertices only (`std::invalid_argument` otherwise); a
/// non-finite value from the solver throws `std::runtime_error`, and so does
/// the largest `double`, which CGAL's heat method returns where its solution is
/// NaN (a face with exactly the same heat at its three corners, as on symmetric
/// meshes).  An approximation of the geodesic distance, at the cost of two
/// sparse solves per base vertex.  The heat method ignores connected
/// components: its values outside the component of the source are replaced by
/// `+infinity`, and its values below 0 (its undershoot near the source) by 0.
/// It ignores `edge_weight_map`.
template <typename Mode = CGAL::Heat_method_3::Intrinsic_Delaunay>
struct Heat_method_distance {};

} // namespace Topological_signatures_3
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIGNATURES_3_DISTANCE_BACKENDS_H
