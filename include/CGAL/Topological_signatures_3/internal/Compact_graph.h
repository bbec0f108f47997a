// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_TOPOLOGICAL_SIGNATURES_3_INTERNAL_COMPACT_GRAPH_H
#define CGAL_TOPOLOGICAL_SIGNATURES_3_INTERNAL_COMPACT_GRAPH_H

#include <CGAL/Topological_signatures_3/internal/vertices_by_index.h>

#include <CGAL/boost/graph/iterator.h>

#include <boost/graph/graph_traits.hpp>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <utility>
#include <vector>

namespace CGAL {
namespace Topological_signatures_3 {
namespace internal {

/// The adjacency of a graph by vertex index, in compressed sparse rows, with a
/// weight per directed edge: built once per mesh, shared read-only by every
/// thread, and walked with unit stride by the shortest-path kernel and the
/// persistence sweep (a mesh's graph traits chase pointers at every step).
struct Compact_graph
{
  typedef std::uint32_t Index;
  std::vector<Index> offsets; // neighbours of i: targets[offsets[i] .. offsets[i + 1])
  std::vector<Index> targets;
  std::vector<double> weights;

  std::size_t number_of_vertices() const { return offsets.empty() ? 0 : offsets.size() - 1; }

  /// `weight(e)` gives the weight of edge `e`; it is checked finite and non-negative.
  template <typename Graph, typename VertexIndexMap, typename EdgeWeight>
  Compact_graph(const Graph& g, VertexIndexMap vim, EdgeWeight weight)
  {
    typedef typename boost::graph_traits<Graph>::vertex_descriptor vertex_descriptor;
    const std::size_t n = num_vertices(g);
    check_vertex_count(n);
    const std::vector<vertex_descriptor> vertex_of = vertices_by_index(g, vim);
    set_offsets(n, [&](std::size_t i) {
      std::size_t degree = 0;
      for (auto e : make_range(out_edges(vertex_of[i], g))) {
        (void)e;
        ++degree;
      }
      return degree;
    });
    // A shortest path is simple, so its length is at most the sum of all the
    // weights: while that sum is finite, no sum of the shortest-path kernels
    // overflows into a false "unreachable".
    double total = 0;
    for (std::size_t i = 0; i < n; ++i)
      for (auto e : make_range(out_edges(vertex_of[i], g)))
        append(i, get(vim, target(e, g)), static_cast<double>(weight(e)), total);
    check_total(total);
  }

  /// From adjacency lists by vertex index: `adjacency[i]` holds the (target,
  /// weight) pairs of the directed edges out of `i`; weights checked as above.
  explicit Compact_graph(const std::vector<std::vector<std::pair<std::size_t, double>>>& adjacency)
  {
    const std::size_t n = adjacency.size();
    check_vertex_count(n);
    set_offsets(n, [&](std::size_t i) { return adjacency[i].size(); });
    double total = 0;
    for (std::size_t i = 0; i < n; ++i)
      for (const auto& [j, w] : adjacency[i]) {
        if (j >= n) throw std::invalid_argument("an edge leads out of the graph");
        append(i, j, w, total);
      }
    check_total(total);
  }

private:
  static void check_vertex_count(std::size_t n)
  {
    if (n >= std::numeric_limits<Index>::max())
      throw std::invalid_argument("the mesh has too many vertices (at most 2^32 - 2)");
  }

  // The row offsets from the out-degree of each vertex, and room for the arcs.
  template <typename Degree>
  void set_offsets(std::size_t n, Degree degree)
  {
    offsets.assign(n + 1, 0);
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t d = degree(i);
      if (d >= std::numeric_limits<Index>::max() - offsets[i])
        throw std::invalid_argument("the mesh has too many edges (at most 2^32 - 2 directed edges)");
      offsets[i + 1] = static_cast<Index>(offsets[i] + d);
    }
    targets.reserve(offsets[n]);
    weights.reserve(offsets[n]);
  }

  void append(std::size_t i, std::size_t j, double w, double& total)
  {
    if (!(w >= 0) || !std::isfinite(w)) {
      std::ostringstream message;
      message << "the edge between vertices " << i << " and " << j << " has weight " << w
              << ": edge weights must be finite and non-negative";
      throw std::invalid_argument(message.str());
    }
    targets.push_back(static_cast<Index>(j));
    weights.push_back(w);
    total += w;
  }

  static void check_total(double total)
  {
    if (!std::isfinite(total))
      throw std::invalid_argument("the edge weights add up beyond the largest double, so path lengths could "
                                  "overflow: scale the weights down");
  }
};

} // namespace internal
} // namespace Topological_signatures_3
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIGNATURES_3_INTERNAL_COMPACT_GRAPH_H
