// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_TOPOLOGICAL_SIGNATURES_3_INTERNAL_SUPERLEVEL_PERSISTENCE_ENGINE_H
#define CGAL_TOPOLOGICAL_SIGNATURES_3_INTERNAL_SUPERLEVEL_PERSISTENCE_ENGINE_H

#include <CGAL/Topological_signatures_3/Persistence_diagram.h>
#include <CGAL/Topological_signatures_3/internal/Compact_graph.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <vector>

namespace CGAL {
namespace Topological_signatures_3 {
namespace internal {

/// Sorts `order` (vertex indices) into the filtration order of SPEC section 2:
/// decreasing value, ties by increasing index.  A strict total order, so the
/// diagram and the saddle and peak of each point are defined uniquely.
template <typename Values>
void sort_superlevel_order(std::vector<std::size_t>& order, const Values& values)
{
  std::sort(order.begin(), order.end(), [&values](std::size_t a, std::size_t b) {
    return values[a] > values[b] || (values[a] == values[b] && a < b);
  });
}

/// 0-dimensional persistence of a superlevel filtration on a graph whose vertices
/// are the indices 0..n-1 (paper's Algorithm 1, with SPEC section 2's total order
/// and elder rule).  The union-find forest lives in rank space (rank = position
/// in the order): the root of a component is then its earliest vertex, i.e. its
/// peak, so the elder rule is "the smaller root survives" and no peak needs to
/// be stored; with path halving the sweep is near-linear.  The work arrays are
/// kept between calls, so that one engine streams over many base vertices
/// without allocating.
class Superlevel_persistence_engine
{
  // 32-bit work arrays: half the memory traffic of size_t in the sweep.
  typedef std::uint32_t Index;
  static constexpr Index absent = std::numeric_limits<Index>::max();

  std::vector<Index> m_rank;    // by vertex: position in the order, or `absent`
  std::vector<Index> m_parent;  // by rank: union-find forest

  // m_rank from an order of some of the vertices 0..n-1.
  template <typename Order>
  void rank_vertices(const Order& order, std::size_t n)
  {
    if (n >= absent) throw std::invalid_argument("too many vertices for the persistence sweep (at most 2^32 - 2)");
    m_rank.assign(n, absent);
    for (std::size_t r = 0; r < order.size(); ++r) m_rank[order[r]] = static_cast<Index>(r);
  }

  Index find(Index r)
  {
    while (m_parent[r] != r) {
      m_parent[r] = m_parent[m_parent[r]];
      r = m_parent[r];
    }
    return r;
  }

public:
  /// The sweep itself, in rank space.  `m`: number of vertices in the
  /// filtration; `vertex_at(r)` and `value_at(r)`: the vertex of rank `r` and its
  /// value; `for_each_earlier_neighbor(r, visit)` calls `visit(q)` for the rank
  /// `q < r` of each neighbour of the vertex of rank `r` that comes before it
  /// (each such neighbour once per edge, in a fixed order).  Writes each point to
  /// `out` (an output iterator of `Persistence_point`): the finite ones as their
  /// component dies, then one essential point per component, in the order of
  /// their peaks.
  template <typename VertexAt, typename ValueAt, typename EarlierNeighborVisitor, typename OutputIterator>
  OutputIterator sweep(std::size_t m, VertexAt vertex_at, ValueAt value_at,
                       EarlierNeighborVisitor for_each_earlier_neighbor, OutputIterator out)
  {
    if (m >= absent) throw std::invalid_argument("too many vertices for the persistence sweep (at most 2^32 - 2)");
    m_parent.resize(m);
    for (std::size_t r = 0; r < m; ++r) {
      const Index rv = static_cast<Index>(r);
      m_parent[rv] = rv;
      Index root = rv; // root of the component of v so far
      for_each_earlier_neighbor(r, [&](Index ru) {
        Index other = find(ru);
        if (other == root) return;
        // Elder rule: the component whose peak comes first survives.
        Index survivor = other, dying = root;
        if (root < other) std::swap(survivor, dying);
        if (dying != rv) { // v alone starts no component when it joins one
          const double birth = value_at(rv), death = value_at(dying);
          if (birth != death) {
            Persistence_point point;
            point.birth = birth;
            point.death = death;
            point.saddle = vertex_at(rv);
            point.peak = vertex_at(dying);
            *out++ = point;
          }
        }
        m_parent[dying] = survivor;
        root = survivor;
      });
    }
    for (std::size_t r = 0; r < m; ++r) {
      if (m_parent[r] != r) continue; // roots are exactly the surviving peaks
      Persistence_point point;
      point.birth = value_at(r);
      point.death = std::numeric_limits<double>::infinity();
      point.peak = vertex_at(r);
      *out++ = point;
    }
    return out;
  }

  /// `order`: the vertices of the filtration in the order of SPEC section 2 (the
  /// others are left out); `values[i]`: value of vertex `i`; `n`: number of
  /// indices; `for_each_neighbor(i, visit)` calls `visit(j)` for each neighbour
  /// `j` of vertex `i`.  Output as `sweep()`.
  template <typename Values, typename NeighborVisitor, typename OutputIterator>
  OutputIterator run(const std::vector<std::size_t>& order, const Values& values, std::size_t n,
                     NeighborVisitor for_each_neighbor, OutputIterator out)
  {
    rank_vertices(order, n);
    return sweep(
        order.size(), [&order](std::size_t r) { return order[r]; },
        [&order, &values](std::size_t r) { return static_cast<double>(values[order[r]]); },
        [&](std::size_t r, auto&& visit) {
          for_each_neighbor(order[r], [&](std::size_t neighbor) {
            const Index ru = m_rank[neighbor];
            if (ru < r) visit(ru); // not later, absent, or v itself
          });
        },
        out);
  }

  /// As `run()`, on a compact adjacency, with the order and its values
  /// (`value[r]`: that of `order[r]`) as `Superlevel_order_sorter` gives them.
  /// The earlier neighbours of a vertex are gathered without a branch on the
  /// comparison of ranks, whose outcome is random: this halves the sweep.
  template <typename OutputIterator>
  OutputIterator run(const std::vector<Index>& order, const std::vector<double>& value, const Compact_graph& graph,
                     OutputIterator out)
  {
    rank_vertices(order, graph.number_of_vertices());
    const Index* rank = m_rank.data();
    const Compact_graph::Index* offsets = graph.offsets.data();
    const Compact_graph::Index* targets = graph.targets.data();
    return sweep(
        order.size(), [&order](std::size_t r) { return static_cast<std::size_t>(order[r]); },
        [&value](std::size_t r) { return value[r]; },
        [&](std::size_t r, auto&& visit) {
          const Index v = order[r], rv = static_cast<Index>(r);
          const Compact_graph::Index first = offsets[v], last = offsets[v + 1];
          constexpr Compact_graph::Index room = 64;
          if (last - first > room) { // a vertex of very high degree
            for (Compact_graph::Index e = first; e < last; ++e)
              if (rank[targets[e]] < rv) visit(rank[targets[e]]);
            return;
          }
          Index earlier[room];
          Index count = 0;
          for (Compact_graph::Index e = first; e < last; ++e) {
            const Index q = rank[targets[e]];
            earlier[count] = q; // kept only if earlier: absent ranks are the largest
            count += q < rv;
          }
          for (Index i = 0; i < count; ++i) visit(earlier[i]);
        },
        out);
  }
};

} // namespace internal
} // namespace Topological_signatures_3
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIGNATURES_3_INTERNAL_SUPERLEVEL_PERSISTENCE_ENGINE_H
