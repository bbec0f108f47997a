// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_TOPOLOGICAL_SIGNATURES_3_INTERNAL_CONNECTED_COMPONENTS_H
#define CGAL_TOPOLOGICAL_SIGNATURES_3_INTERNAL_CONNECTED_COMPONENTS_H

#include <CGAL/Topological_signatures_3/internal/vertices_by_index.h>

#include <CGAL/boost/graph/iterator.h>

#include <boost/graph/graph_traits.hpp>

#include <cstddef>
#include <vector>

namespace CGAL {
namespace Topological_signatures_3 {
namespace internal {

/// Label of the connected component of each vertex (by vertex index), labels
/// 0, 1, ... in the order of their smallest vertex index.  Returns their number.
template <typename Graph, typename VertexIndexMap>
std::size_t connected_component_labels(const Graph& g, VertexIndexMap vim, std::vector<std::size_t>& label)
{
  typedef typename boost::graph_traits<Graph>::vertex_descriptor vertex_descriptor;
  const std::size_t n = num_vertices(g);
  const std::size_t unset = static_cast<std::size_t>(-1);
  const std::vector<vertex_descriptor> vertex_of = vertices_by_index(g, vim);
  label.assign(n, unset);
  std::size_t count = 0;
  std::vector<std::size_t> stack;
  for (std::size_t start = 0; start < n; ++start) {
    if (label[start] != unset) continue;
    label[start] = count;
    stack.push_back(start);
    while (!stack.empty()) {
      const std::size_t i = stack.back();
      stack.pop_back();
      for (auto e : make_range(out_edges(vertex_of[i], g))) {
        const std::size_t j = get(vim, target(e, g));
        if (label[j] == unset) {
          label[j] = count;
          stack.push_back(j);
        }
      }
    }
    ++count;
  }
  return count;
}

} // namespace internal
} // namespace Topological_signatures_3
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIGNATURES_3_INTERNAL_CONNECTED_COMPONENTS_H
