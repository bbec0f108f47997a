// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_TOPOLOGICAL_SIGNATURES_3_INTERNAL_VERTICES_BY_INDEX_H
#define CGAL_TOPOLOGICAL_SIGNATURES_3_INTERNAL_VERTICES_BY_INDEX_H

#include <CGAL/boost/graph/iterator.h>

#include <boost/graph/graph_traits.hpp>

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {
namespace Topological_signatures_3 {
namespace internal {

/// The vertex of each index of `vim`, checked to number the vertices of `g`
/// 0 .. num_vertices(g) - 1, each once.  Every distance field and diagram is
/// indexed that way; an index map with a gap (a `Surface_mesh` whose removed
/// vertices were not collected: `num_vertices()` counts them, `vertices()` skips
/// them) or a repeat would leave an index without a vertex, and walking its
/// edges would read out of bounds.
template <typename Graph, typename VertexIndexMap>
std::vector<typename boost::graph_traits<Graph>::vertex_descriptor> vertices_by_index(const Graph& g,
                                                                                      VertexIndexMap vim)
{
  typedef typename boost::graph_traits<Graph>::vertex_descriptor vertex_descriptor;
  const std::size_t n = static_cast<std::size_t>(num_vertices(g));
  std::vector<vertex_descriptor> vertex_of(n);
  std::vector<bool> seen(n, false);
  std::size_t count = 0;
  for (vertex_descriptor v : make_range(vertices(g))) {
    const std::size_t i = static_cast<std::size_t>(get(vim, v));
    if (i >= n)
      throw std::invalid_argument("the vertex index map gives index " + std::to_string(i) + ", out of 0.." +
                                  std::to_string(n) + "-1 (num_vertices - 1)");
    if (seen[i])
      throw std::invalid_argument("the vertex index map gives index " + std::to_string(i) + " to two vertices");
    seen[i] = true;
    vertex_of[i] = v;
    ++count;
  }
  if (count != n)
    throw std::invalid_argument("the graph lists " + std::to_string(count) + " vertices but num_vertices() is " +
                                std::to_string(n) +
                                ": the vertex indices must be 0..num_vertices-1 without gaps (a Surface_mesh "
                                "with removed vertices needs collect_garbage() first)");
  return vertex_of;
}

} // namespace internal
} // namespace Topological_signatures_3
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIGNATURES_3_INTERNAL_VERTICES_BY_INDEX_H
