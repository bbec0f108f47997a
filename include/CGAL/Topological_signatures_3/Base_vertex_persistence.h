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
/// \tparam Graph a model of `FaceListGraph` (triangle faces for the heat and
///         exact backends), as for `geodesic_distances()`.
/// \tparam NamedParameters the named parameters of `geodesic_distances()`.  They
///         are kept by value; what they refer to (maps, containers) must outlive
///         the object.
template <typename Graph, typename NamedParameters = parameters::Default_named_parameters>
class Base_vertex_persistence
{
  typedef internal::Base_vertex_pipeline<Graph, NamedParameters> Pipeline;
  const Graph* m_graph;
  NamedParameters m_np;
  Pipeline m_pipeline;

public:
  typedef typename boost::graph_traits<Graph>::vertex_descriptor vertex_descriptor;

  /// Builds the distance backend of `g` (the backend named by `np`,
  /// `Dijkstra_distance()` by default); throws `std::invalid_argument` on a non-finite point or
  /// a bad edge weight, as `geodesic_distances()`.
  explicit Base_vertex_persistence(const Graph& g, const NamedParameters& np = parameters::default_values())
    : m_graph(&g), m_np(np), m_pipeline(g, m_np)
  {}

  /// A second object for another thread, sharing the read-only parts of `other`.
  Base_vertex_persistence(const Base_vertex_persistence& other)
    : m_graph(other.m_graph), m_np(other.m_np), m_pipeline(other.m_pipeline, *other.m_graph, m_np)
  {}

  Base_vertex_persistence& operator=(const Base_vertex_persistence&) = delete;

  std::size_t number_of_vertices() const { return m_pipeline.number_of_vertices(); }

  /// The distances from `x` (SPEC section 1), by vertex index (the vertex index
  /// map of the named parameters), `+infinity` where unreachable.  Valid until
  /// the next query.  Throws `std::invalid_argument` if `x` is not a vertex of the graph.
  const std::vector<double>& distances(vertex_descriptor x) { return m_pipeline.distances(m_pipeline.index_of(x)); }

  /// The persistence diagram of `x`, as `vertex_persistence_diagram()` gives it.
  /// Valid until the next query.
  const Persistence_diagram& diagram(vertex_descriptor x) { return m_pipeline.diagram(m_pipeline.index_of(x)); }

  /// The diagram of `x` and, in `distances`, its distances (as `distances(x)`),
  /// from one shortest-path computation.
  const Persistence_diagram& diagram(vertex_descriptor x, std::vector<double>& distances)
  {
    return m_pipeline.diagram(m_pipeline.index_of(x), &distances);
  }
};

} // namespace Topological_signatures_3
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIGNATURES_3_BASE_VERTEX_PERSISTENCE_H
