// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_TOPOLOGICAL_SIGNATURES_3_BASE_VERTEX_PERSISTENCE_H
#define CGAL_TOPOLOGICAL_SIGNATURES_3_BASE_VERTEX_PERSISTENCE_H

#include <CGAL/Topological_signatures_3/Persistence_diagram.h>
#include <CGAL/Topological_signatures_3/internal/Base_vertex_pipeline.h>
#include <CGAL/Topological_signatures_3/parameters.h>

#include <cstddef>
#include <vector>

namespace CGAL {
namespace Topological_signatures_3 {

/// \ingroup PkgTopologicalSignatures3Ref
/// The distances from base vertices and their persistence diagrams, one base
/// vertex after another, on one graph.  The distance backend (the compact
/// adjacency with its edge lengths; the heat method's factorizations; the
/// exact backend's structures) is built once, at construction, and every query
/// reuses it and the work arrays: O(n + edges) memory, never an n x n matrix.
/// `geodesic_distances()` and `vertex_persistence_diagram()` build it at each
/// call; `compute_vertex_persistence_diagrams()` and
/// `compute_vertex_signatures()` do this, in parallel, over a list of base
/// vertices.  Use this class when each base vertex needs more than its diagram
/// (its distances as well, or a second mesh beside it, as the stability check of
/// `toposig stability` does).
///
/// An object is not thread-safe: give each thread its own.  A copy shares the
/// read-only parts of the first (the compact adjacency, the heat method's
/// factorizations, the edge lengths), so copies for threads cost little; the
/// results never depend on which object computes them.  Copy an object while no
/// other thread is using it (the copy reads its state); a copy stays valid after
/// the object it was copied from is destroyed.
///
/// \tparam Graph a model of `VertexPointGraph` (plus `FaceListGraph` and
///         `HalfedgeListGraph` for the exact and heat backends), as for
///         `geodesic_distances()`.
/// \tparam NamedParameters a sequence of the named parameters of the
///         constructor.  They are kept by value; what they refer to (maps,
///         containers) must outlive the object.
template <typename Graph, typename NamedParameters = parameters::Default_named_parameters>
class Base_vertex_persistence
{
  typedef internal::Base_vertex_pipeline<Graph, NamedParameters> Pipeline;
  const Graph* m_graph;
  NamedParameters m_np;
  Pipeline m_pipeline;

public:
  typedef typename boost::graph_traits<Graph>::vertex_descriptor vertex_descriptor;

  /// Builds the distance backend of `g`, the one named by `np`.
  ///
  /// \param g the graph; it must outlive the object.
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
  ///                           `num_vertices(g) - 1`: the indices of the saddles and peaks, and of the tie rule
  ///                           (of two equal distances, the smaller index comes first)}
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
  /// \throws std::invalid_argument as `geodesic_distances()` (the checks of the
  ///         points, edge weights, vertex index map and faces are made here, once).
  explicit Base_vertex_persistence(const Graph& g, const NamedParameters& np = parameters::default_values())
    : m_graph(&g), m_np(np), m_pipeline(g, m_np)
  {}

  /// A second object for another thread, sharing the read-only parts of `other`.
  Base_vertex_persistence(const Base_vertex_persistence& other)
    : m_graph(other.m_graph), m_np(other.m_np), m_pipeline(other.m_pipeline, *other.m_graph, m_np)
  {}

  Base_vertex_persistence& operator=(const Base_vertex_persistence&) = delete;

  /// The number of vertices of the graph: the size of the vectors of distances.
  std::size_t number_of_vertices() const { return m_pipeline.number_of_vertices(); }

  /// The distances from `x` (SPEC section 1), by vertex index (the vertex index
  /// map of the named parameters), `+infinity` where unreachable.  Valid until
  /// the next query.  Throws `std::invalid_argument` if `x` is not a vertex of the
  /// graph, and `std::runtime_error` as `geodesic_distances()`.
  const std::vector<double>& distances(vertex_descriptor x) { return m_pipeline.distances(m_pipeline.index_of(x)); }

  /// The persistence diagram of `x`, as `vertex_persistence_diagram()` gives it.
  /// Valid until the next query.  Throws `std::invalid_argument` if `x` is not a
  /// vertex of the graph, and `std::runtime_error` as `geodesic_distances()`.
  const Persistence_diagram& diagram(vertex_descriptor x) { return m_pipeline.diagram(m_pipeline.index_of(x)); }

  /// The diagram of `x` and, in `distances`, its distances (as `distances(x)`),
  /// from one shortest-path computation.  The diagram is valid until the next query.
  const Persistence_diagram& diagram(vertex_descriptor x, std::vector<double>& distances)
  {
    return m_pipeline.diagram(m_pipeline.index_of(x), &distances);
  }
};

} // namespace Topological_signatures_3
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIGNATURES_3_BASE_VERTEX_PERSISTENCE_H
