// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_TOPOLOGICAL_SIGNATURES_3_INTERNAL_SUPERLEVEL_PERSISTENCE_ENGINE_H
#define CGAL_TOPOLOGICAL_SIGNATURES_3_INTERNAL_SUPERLEVEL_PERSISTENCE_ENGINE_H

#include <CGAL/Topological_signatures_3/Persistence_diagram.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <sstream>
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

/// Makes an order produced by increasing values (a Dijkstra settle order, for
/// instance) into the filtration order: reversed, then each run of equal values
/// sorted by index.  Linear when the runs are short, as they are on meshes.
template <typename Values>
void superlevel_order_from_increasing(std::vector<std::size_t>& order, const Values& values)
{
  std::reverse(order.begin(), order.end());
  for (std::size_t i = 0; i < order.size();) {
    std::size_t j = i + 1;
    while (j < order.size() && values[order[j]] == values[order[i]]) ++j;
    if (j - i > 1) std::sort(order.begin() + i, order.begin() + j);
    i = j;
  }
}

/// 0-dimensional persistence of a superlevel filtration on a graph whose vertices
/// are the indices 0..n-1 (paper's Algorithm 1, with SPEC section 2's total order
/// and elder rule).  Union-find with path halving: near-linear once the vertices
/// are ordered.  The work arrays are kept between calls, so that one engine can
/// stream over many base vertices without allocating.
class Superlevel_persistence_engine
{
  static constexpr std::size_t absent = std::numeric_limits<std::size_t>::max();

  std::vector<std::size_t> m_rank;      // position in the order, or `absent`
  std::vector<std::size_t> m_parent;    // union-find forest over vertex indices
  std::vector<std::size_t> m_peak;      // for a root: its component's peak (a vertex index)

  std::size_t find(std::size_t v)
  {
    while (m_parent[v] != v) {
      m_parent[v] = m_parent[m_parent[v]];
      v = m_parent[v];
    }
    return v;
  }

public:
  /// `order`: the vertices of the filtration in the order of SPEC section 2 (the
  /// others are left out); `values[i]`: value of vertex `i`; `n`: number of
  /// indices; `for_each_neighbor(i, visit)` calls `visit(j)` for each neighbour
  /// `j` of vertex `i`.  Writes each point to `out` (an output iterator of
  /// `Persistence_point`): the finite ones as their component dies, then one
  /// essential point per component, in the order of their peaks.
  template <typename Values, typename NeighborVisitor, typename OutputIterator>
  OutputIterator run(const std::vector<std::size_t>& order, const Values& values, std::size_t n,
                     NeighborVisitor for_each_neighbor, OutputIterator out)
  {
    m_rank.assign(n, absent);
    m_parent.resize(n);
    m_peak.resize(n);
    for (std::size_t r = 0; r < order.size(); ++r) m_rank[order[r]] = r;

    for (std::size_t r = 0; r < order.size(); ++r) {
      const std::size_t v = order[r];
      m_parent[v] = v;
      m_peak[v] = v;
      std::size_t root = v; // root of the component of v so far
      for_each_neighbor(v, [&](std::size_t u) {
        if (m_rank[u] >= r) return; // later, absent, or v itself
        std::size_t ru = find(u);
        if (ru == root) return;
        // Elder rule: the component with the higher peak (earlier in the order) survives.
        std::size_t survivor = ru, dying = root;
        if (m_rank[m_peak[root]] < m_rank[m_peak[ru]]) std::swap(survivor, dying);
        if (dying != v) { // v alone starts no component when it joins one
          const std::size_t p = m_peak[dying];
          if (values[v] != values[p]) {
            Persistence_point point;
            point.birth = values[v];
            point.death = values[p];
            point.saddle = v;
            point.peak = p;
            *out++ = point;
          }
        }
        m_parent[dying] = survivor;
        root = survivor;
      });
    }
    for (std::size_t v : order) {
      if (m_peak[find(v)] != v) continue;
      Persistence_point point;
      point.birth = values[v];
      point.death = std::numeric_limits<double>::infinity();
      point.peak = v;
      *out++ = point;
    }
    return out;
  }
};

} // namespace internal
} // namespace Topological_signatures_3
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIGNATURES_3_INTERNAL_SUPERLEVEL_PERSISTENCE_ENGINE_H
