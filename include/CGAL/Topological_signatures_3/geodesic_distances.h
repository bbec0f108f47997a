// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_TOPOLOGICAL_SIGNATURES_3_GEODESIC_DISTANCES_H
#define CGAL_TOPOLOGICAL_SIGNATURES_3_GEODESIC_DISTANCES_H

#include <CGAL/Topological_signatures_3/internal/Base_vertex_pipeline.h>
#include <CGAL/Topological_signatures_3/parameters.h>

#include <CGAL/boost/graph/iterator.h>

namespace CGAL {
namespace Topological_signatures_3 {

/// \ingroup PkgTopologicalSignatures3Ref
/// Computes the distance function `f_x` of a base vertex `x` (SPEC section 1):
/// the distance from `source` to every vertex, written to `distance_map`; 0 at
/// `source`, `+infinity` for the vertices of other connected components (and
/// isolated vertices).  Every vertex of `g` is written.
///
/// Each call builds the distance backend; for the diagrams or signatures of many
/// base vertices use `compute_vertex_persistence_diagrams()` or
/// `compute_vertex_signatures()`, and for the distances of one base vertex after
/// another `Base_vertex_persistence`.
///
/// \tparam Graph a model of `VertexPointGraph` (`VertexListGraph`, `EdgeListGraph`
///         and `IncidenceGraph` with vertex points); the exact and heat backends
///         need a triangle mesh (`FaceListGraph`, `HalfedgeListGraph`).
/// \tparam VertexDistanceMap a model of `WritablePropertyMap` with
///         `boost::graph_traits<Graph>::%vertex_descriptor` as key type and `double`
///         as value type.
/// \tparam NamedParameters a sequence of named parameters.
///
/// \param g the mesh.
/// \param source the base vertex.
/// \param distance_map receives the distances.
/// \param np an optional sequence of named parameters among the ones listed below.
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{distance_backend}
///     \cgalParamDescription{how the distance function `f_x` of a base vertex is computed}
///     \cgalParamType{`Dijkstra_distance`, `Boost_dijkstra_distance`, `Exact_geodesic_distance` or
///                    `Heat_method_distance<Mode>`}
///     \cgalParamDefault{`Dijkstra_distance()`}
///     \cgalParamExtra{The exact and heat backends need a triangle mesh whose faces have non-zero area and
///                     edges a length between 1e-60 and 1e60; the heat backend also needs every vertex on a face.}
///   \cgalParamNEnd
///   \cgalParamNBegin{edge_weight_map}
///     \cgalParamDescription{a property map associating a weight to each edge of `g`: the distances of the two
///                           Dijkstra backends are the lengths of the shortest paths for these weights}
///     \cgalParamType{a class model of `ReadablePropertyMap` with `boost::graph_traits<Graph>::%edge_descriptor`
///                    as key type and a number type convertible to `double` as value type}
///     \cgalParamDefault{the Euclidean length of the edge}
///     \cgalParamExtra{Each weight must be finite and non-negative, and their sum at most the largest `double`.
///                     The exact and heat backends ignore this parameter.}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{a property map associating points to the vertices of `g`}
///     \cgalParamType{a class model of `ReadablePropertyMap` with `boost::graph_traits<Graph>::%vertex_descriptor`
///                    as key type and a point type of a \cgal Kernel as value type}
///     \cgalParamDefault{`boost::get(CGAL::vertex_point, g)`}
///     \cgalParamExtra{Every coordinate must be finite and at most 1e150 in magnitude, whatever the backend.
///                     An internal property map for `CGAL::vertex_point_t` must be available in `Graph` even
///                     when this parameter is given (see `VertexPointGraph`).}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_index_map}
///     \cgalParamDescription{a property map associating to each vertex of `g` a unique index between `0` and
///                           `num_vertices(g) - 1`}
///     \cgalParamType{a class model of `ReadablePropertyMap` with `boost::graph_traits<Graph>::%vertex_descriptor`
///                    as key type and `std::size_t` as value type}
///     \cgalParamDefault{an automatically indexed internal map}
///   \cgalParamNEnd
///   \cgalParamNBegin{halfedge_index_map}
///     \cgalParamDescription{a property map associating to each halfedge of `g` a unique index between `0` and
///                           `num_halfedges(g) - 1`, passed to `CGAL::Surface_mesh_shortest_path`}
///     \cgalParamType{a class model of `ReadablePropertyMap` with `boost::graph_traits<Graph>::%halfedge_descriptor`
///                    as key type and `std::size_t` as value type}
///     \cgalParamDefault{an automatically indexed internal map}
///     \cgalParamExtra{Read by the exact backend only.}
///   \cgalParamNEnd
///   \cgalParamNBegin{face_index_map}
///     \cgalParamDescription{a property map associating to each face of `g` a unique index between `0` and
///                           `num_faces(g) - 1`, passed to `CGAL::Surface_mesh_shortest_path`}
///     \cgalParamType{a class model of `ReadablePropertyMap` with `boost::graph_traits<Graph>::%face_descriptor`
///                    as key type and `std::size_t` as value type}
///     \cgalParamDefault{an automatically indexed internal map}
///     \cgalParamExtra{Read by the exact backend only.}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// \throws std::invalid_argument (before any distance is computed) when a
///         vertex has a NaN or infinite coordinate, or one beyond 1e150 in
///         magnitude (the message names the first, by index, in the order of
///         `vertices(g)`); with a Dijkstra backend, an edge weight is negative or
///         not finite (the message names the two vertices of the edge) or the
///         weights add up beyond the largest `double`; the vertex index map does
///         not number the vertices `0` to `num_vertices(g) - 1`, each once (a
///         `Surface_mesh` with removed vertices: call `collect_garbage()` first);
///         the mesh has more than 2^32 - 2 vertices (2^31 - 2 for
///         `Dijkstra_distance` from a single source) or more than 2^32 - 2
///         directed edges; with the exact and heat backends, a face is not a
///         triangle, has zero area (`Collinear_3` of the kernel), or has an edge
///         shorter than 1e-60 or longer than 1e60 (the message names the face by
///         its position in `faces(g)`); with the heat backend, a vertex lies on
///         no face; the index of `source` is not in `[0, num_vertices(g))`.
/// \throws std::runtime_error when the heat method gives, in the component of
///         `source`, a non-finite distance or the largest `double` (its mark of a
///         NaN solution, see `Heat_method_distance`).
///
/// Complexity, for `n` vertices and `E` edges: the construction of the backend
/// (the compact adjacency, O(n + E), and the backend's own set-up), one query
/// of the backend, and O(n) to fill `distance_map`.
template <typename Graph, typename VertexDistanceMap, typename CGAL_NP_TEMPLATE_PARAMETERS>
void geodesic_distances(const Graph& g, typename boost::graph_traits<Graph>::vertex_descriptor source,
                        VertexDistanceMap distance_map, const CGAL_NP_CLASS& np = parameters::default_values())
{
  internal::Base_vertex_pipeline<Graph, CGAL_NP_CLASS> pipeline(g, np);
  const std::vector<double>& d = pipeline.distances(pipeline.index_of(source));
  auto vim = pipeline.vertex_index_map();
  for (auto v : make_range(vertices(g))) put(distance_map, v, d[get(vim, v)]);
}

} // namespace Topological_signatures_3
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIGNATURES_3_GEODESIC_DISTANCES_H
