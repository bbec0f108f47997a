// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_TOPOLOGICAL_SIGNATURES_3_INTERNAL_COMPACT_DIJKSTRA_SOLVER_H
#define CGAL_TOPOLOGICAL_SIGNATURES_3_INTERNAL_COMPACT_DIJKSTRA_SOLVER_H

#include <CGAL/Topological_signatures_3/internal/Compact_graph.h>

#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

namespace CGAL {
namespace Topological_signatures_3 {
namespace internal {

/// Single-source shortest paths on a `Compact_graph`: Dijkstra with an indexed
/// 4-ary heap (decrease-key in place, so the heap never holds more than the
/// frontier).  It computes the same doubles as Boost.Graph's Dijkstra: each
/// distance is the minimum, over the neighbours settled before it, of the same
/// sums `d(u) + w(u, v)`, whatever the order of equal keys.  The graph is shared;
/// the heap and work arrays are per solver (one per thread).
class Compact_dijkstra_solver
{
  typedef Compact_graph::Index Index;
  static constexpr Index not_in_heap = std::numeric_limits<Index>::max();
  static constexpr Index settled_mark = not_in_heap - 1;

  std::shared_ptr<const Compact_graph> m_graph;
  // Heap of vertex indices keyed by the distance array.  (Measured on
  // mannequin-devil: this layout beats a heap of (key, vertex) entries, a lazy
  // binary heap, a radix heap and a bucket queue of width half the shortest edge.)
  std::vector<Index> m_heap;      // a 4-ary min-heap on distance
  std::vector<Index> m_position;  // place in m_heap, or not_in_heap / settled_mark

  void sift_up(std::size_t i, const double* d)
  {
    const Index v = m_heap[i];
    const double key = d[v];
    while (i > 0) {
      const std::size_t parent = (i - 1) / 4;
      const Index p = m_heap[parent];
      if (d[p] <= key) break;
      m_heap[i] = p;
      m_position[p] = static_cast<Index>(i);
      i = parent;
    }
    m_heap[i] = v;
    m_position[v] = static_cast<Index>(i);
  }

  void sift_down(std::size_t i, const double* d)
  {
    const std::size_t size = m_heap.size();
    const Index v = m_heap[i];
    const double key = d[v];
    for (;;) {
      const std::size_t first = 4 * i + 1;
      if (first >= size) break;
      std::size_t best = first;
      double best_key = d[m_heap[first]];
      const std::size_t last = first + 4 < size ? first + 4 : size;
      for (std::size_t c = first + 1; c < last; ++c) {
        const double k = d[m_heap[c]];
        if (k < best_key) {
          best_key = k;
          best = c;
        }
      }
      if (key <= best_key) break;
      m_heap[i] = m_heap[best];
      m_position[m_heap[i]] = static_cast<Index>(i);
      i = best;
    }
    m_heap[i] = v;
    m_position[v] = static_cast<Index>(i);
  }

public:
  explicit Compact_dijkstra_solver(std::shared_ptr<const Compact_graph> graph) : m_graph(std::move(graph)) {}

  std::size_t number_of_vertices() const { return m_graph->number_of_vertices(); }

  /// Distances by vertex index, `+infinity` where unreachable; `settled`, when
  /// given, receives the reached vertices by increasing distance.
  void operator()(std::size_t source, std::vector<double>& distances, std::vector<std::size_t>* settled = nullptr)
  {
    const std::size_t n = number_of_vertices();
    distances.assign(n, std::numeric_limits<double>::infinity());
    m_position.assign(n, not_in_heap);
    m_heap.clear();
    if (settled) settled->clear();
    const Index* offsets = m_graph->offsets.data();
    const Index* targets = m_graph->targets.data();
    const double* weights = m_graph->weights.data();
    double* d = distances.data();

    d[source] = 0;
    m_heap.push_back(static_cast<Index>(source));
    m_position[source] = 0;
    while (!m_heap.empty()) {
      const Index u = m_heap.front();
      m_position[u] = settled_mark;
      const Index last = m_heap.back();
      m_heap.pop_back();
      if (!m_heap.empty()) {
        m_heap[0] = last;
        sift_down(0, d);
      }
      if (settled) settled->push_back(u);
      const double du = d[u];
      for (Index k = offsets[u]; k < offsets[u + 1]; ++k) {
        const Index v = targets[k];
        const Index pos = m_position[v];
        if (pos == settled_mark) continue;
        const double candidate = du + weights[k];
        if (candidate < d[v]) {
          d[v] = candidate;
          if (pos == not_in_heap) {
            m_heap.push_back(v);
            sift_up(m_heap.size() - 1, d);
          } else {
            sift_up(pos, d);
          }
        }
      }
    }
  }
};

} // namespace internal
} // namespace Topological_signatures_3
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIGNATURES_3_INTERNAL_COMPACT_DIJKSTRA_SOLVER_H
