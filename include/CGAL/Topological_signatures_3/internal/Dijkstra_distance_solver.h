// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_TOPOLOGICAL_SIGNATURES_3_INTERNAL_DIJKSTRA_DISTANCE_SOLVER_H
#define CGAL_TOPOLOGICAL_SIGNATURES_3_INTERNAL_DIJKSTRA_DISTANCE_SOLVER_H

#include <CGAL/Topological_signatures_3/internal/euclidean_length.h>
#include <CGAL/Topological_signatures_3/internal/vertices_by_index.h>

#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/properties.h>

#include <boost/graph/dijkstra_shortest_paths.hpp>
#include <boost/property_map/property_map.hpp>

#include <cstddef>
#include <limits>
#include <vector>

namespace CGAL {
namespace Topological_signatures_3 {
namespace internal {

/// The Euclidean edge lengths of a graph, computed once into a dynamic edge property.
template <typename Graph, typename VertexPointMap>
typename boost::property_map<Graph, CGAL::dynamic_edge_property_t<double> >::const_type
euclidean_edge_lengths(const Graph& g, VertexPointMap vpm)
{
  auto lengths = get(CGAL::dynamic_edge_property_t<double>(), g);
  for (auto e : make_range(edges(g))) {
    put(lengths, e, euclidean_length(get(vpm, source(e, g)), get(vpm, target(e, g))));
  }
  return lengths;
}

/// Single-source shortest paths on the 1-skeleton through Boost.Graph.
template <typename Graph, typename VertexIndexMap, typename EdgeWeightMap>
class Dijkstra_distance_solver
{
  typedef typename boost::graph_traits<Graph>::vertex_descriptor vertex_descriptor;

  const Graph& m_graph;
  VertexIndexMap m_vim;
  EdgeWeightMap m_weights;
  std::vector<vertex_descriptor> m_vertex_of;

public:
  Dijkstra_distance_solver(const Graph& g, VertexIndexMap vim, EdgeWeightMap weights)
    : m_graph(g), m_vim(vim), m_weights(weights), m_vertex_of(vertices_by_index(g, vim))
  {
    // The weights were checked when the compact graph was built (Compact_graph).
  }

  std::size_t number_of_vertices() const { return m_vertex_of.size(); }

  /// Distances by vertex index from vertex `source` (an index), `+infinity` where
  /// unreachable.
  void operator()(std::size_t source, std::vector<double>& distances) const
  {
    const double inf = std::numeric_limits<double>::infinity();
    distances.assign(m_vertex_of.size(), inf);
    auto distance_map = boost::make_iterator_property_map(distances.begin(), m_vim);
    boost::dijkstra_shortest_paths(m_graph, m_vertex_of[source],
                                   boost::weight_map(m_weights)
                                       .vertex_index_map(m_vim)
                                       .distance_map(distance_map)
                                       .distance_inf(inf));
  }
};

} // namespace internal
} // namespace Topological_signatures_3
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIGNATURES_3_INTERNAL_DIJKSTRA_DISTANCE_SOLVER_H
