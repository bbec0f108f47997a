// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_TOPOLOGICAL_SIGNATURES_3_INTERNAL_MULTI_SOURCE_DIJKSTRA_SOLVER_H
#define CGAL_TOPOLOGICAL_SIGNATURES_3_INTERNAL_MULTI_SOURCE_DIJKSTRA_SOLVER_H

#include <CGAL/Topological_signatures_3/internal/Compact_graph.h>
#include <CGAL/Topological_signatures_3/internal/Indexed_four_ary_heap.h>

#include <algorithm>
#include <cstddef>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {
namespace Topological_signatures_3 {
namespace internal {

/// The single-source shortest paths from up to `lanes` nearby sources at once,
/// one lane per source: each vertex holds one tentative distance per lane, and
/// one heap, keyed by the smallest of them, orders the work of all the lanes.
///
/// Why: from neighbouring sources the distance fields are nearly parallel, so a
/// vertex is final in every lane at about the same time; the heap operations,
/// which are most of a Dijkstra run, are then shared by the lanes (the cost per
/// base vertex for each number of lanes is on the performance page).
///
/// Exactness: the loop is a label-correcting one (a vertex whose lane improves
/// after its pop goes back into the heap), so it ends at the fixpoint where
/// `d(v) <= d(u) + w(u, v)` holds for every edge and lane, with each value the
/// floating-point length of a path, summed from its source.  That fixpoint is
/// unique and is what Dijkstra computes (induction on Dijkstra's settle order:
/// the tree parent `u` of `v` is exact first, so `d(v) <= d(u) + w = D(v)`), so
/// every lane holds the same doubles as a single-source run, whatever the order
/// of the work; `multi_source_dijkstra_equals_single_source` tests it bit for bit.
class Multi_source_dijkstra_solver
{
public:
  typedef Compact_graph::Index Index;
  static constexpr std::size_t lanes = 12; // a vertex, its ring and half the next one

private:
  static constexpr Index not_in_heap = ~Index(0);

  // Two cache lines per vertex: the lanes, the heap key (the smallest lane)
  // and the heap position.
  struct alignas(64) State
  {
    double distance[lanes];
    double key;
    Index position;
  };
  struct Smallest_lane_key
  {
    static double key(const State& s) { return s.key; }
  };

  std::shared_ptr<const Compact_graph> m_graph;
  Indexed_four_ary_heap<Smallest_lane_key> m_heap;
  std::vector<State> m_state;
  std::vector<double> m_lanes; // by lane, then vertex: the result

  static double smallest(const double* d)
  {
    double m = d[0];
    for (std::size_t k = 1; k < lanes; ++k) m = std::min(m, d[k]);
    return m;
  }

public:
  explicit Multi_source_dijkstra_solver(std::shared_ptr<const Compact_graph> graph) : m_graph(std::move(graph)) {}

  std::size_t number_of_vertices() const { return m_graph->number_of_vertices(); }

  /// Runs from `sources[0 .. count)` (at most `lanes`, any vertices, repeats
  /// allowed; nearby ones make it fast).
  void run(const Index* sources, std::size_t count)
  {
    const std::size_t n = number_of_vertices();
    if (count == 0 || count > lanes) throw std::invalid_argument("a batch holds from 1 to " + std::to_string(lanes) + " sources");
    if (n >= not_in_heap) throw std::invalid_argument("the mesh has too many vertices (at most 2^32 - 2)");
    for (std::size_t k = 0; k < count; ++k)
      if (sources[k] >= n) throw std::invalid_argument("a source is not a vertex of the graph");
    constexpr double infinity = std::numeric_limits<double>::infinity();
    State blank;
    std::fill(blank.distance, blank.distance + lanes, infinity);
    blank.key = infinity;
    blank.position = not_in_heap;
    m_state.assign(n, blank);
    m_heap.reserve(n);
    m_heap.clear();
    const Index* offsets = m_graph->offsets.data();
    const Index* targets = m_graph->targets.data();
    const double* weights = m_graph->weights.data();
    State* state = m_state.data();

    for (std::size_t k = 0; k < count; ++k) state[sources[k]].distance[k] = 0;
    // Each source starts with its edge to the others as an upper bound in their
    // lanes (any upper bound that is a path length leaves the fixpoint as it
    // is), so that the lanes start in step.
    for (std::size_t k = 0; k < count; ++k)
      for (Index e = offsets[sources[k]]; e < offsets[sources[k] + 1]; ++e)
        for (std::size_t j = 0; j < count; ++j)
          if (targets[e] == sources[j]) {
            double& d = state[sources[j]].distance[k];
            d = std::min(d, weights[e]);
          }
    for (std::size_t k = 0; k < count; ++k) {
      State& s = state[sources[k]];
      if (s.position != not_in_heap) continue; // a repeated source
      s.key = smallest(s.distance);
      m_heap.push(sources[k], state);
    }

    while (!m_heap.empty()) {
      const Index u = m_heap.top();
      m_heap.pop(state);
      state[u].position = not_in_heap;
      double du[lanes];
      std::copy(state[u].distance, state[u].distance + lanes, du);
      for (Index e = offsets[u]; e < offsets[u + 1]; ++e) {
        State& sv = state[targets[e]];
        const double w = weights[e];
        bool improved = false;
        double next[lanes];
        for (std::size_t k = 0; k < lanes; ++k) {
          const double candidate = du[k] + w;
          improved |= candidate < sv.distance[k];
          next[k] = std::min(candidate, sv.distance[k]);
        }
        if (!improved) continue;
        std::copy(next, next + lanes, sv.distance);
        const double key = smallest(next);
        const bool in_heap = sv.position != not_in_heap;
        if (in_heap && !(key < sv.key)) continue; // a lane other than the smallest improved
        sv.key = key;
        m_heap.push_or_decrease(targets[e], in_heap, state);
      }
    }

    // By lane, for the sorts and sweeps that follow (one pass over the states).
    m_lanes.resize(count * n);
    for (std::size_t v = 0; v < n; ++v)
      for (std::size_t k = 0; k < count; ++k) m_lanes[k * n + v] = state[v].distance[k];
  }

  /// The distances of lane `k` of the last run, by vertex index (`+infinity` where unreachable).
  const double* lane(std::size_t k) const { return m_lanes.data() + k * number_of_vertices(); }
};

} // namespace internal
} // namespace Topological_signatures_3
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIGNATURES_3_INTERNAL_MULTI_SOURCE_DIJKSTRA_SOLVER_H
