// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_TOPOLOGICAL_SIGNATURES_3_INTERNAL_COMPACT_DIJKSTRA_SOLVER_H
#define CGAL_TOPOLOGICAL_SIGNATURES_3_INTERNAL_COMPACT_DIJKSTRA_SOLVER_H

#include <CGAL/Topological_signatures_3/internal/Compact_graph.h>
#include <CGAL/Topological_signatures_3/internal/Indexed_four_ary_heap.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <stdexcept>
#include <vector>

namespace CGAL {
namespace Topological_signatures_3 {
namespace internal {

/// The state of a vertex during a run of `Compact_dijkstra_solver`: its
/// tentative distance and its place in the heap side by side, so that the
/// relaxation of an edge touches one cache line of the target, not two.
struct Dijkstra_vertex_state
{
  typedef Compact_graph::Index Index;
  // Heap positions are below `settled_base`; a settled vertex has
  // settled_base + the time at which it was settled.
  static constexpr Index settled_base = Index(1) << 31;
  static constexpr Index not_in_heap = settled_base - 1;

  double distance;
  Index position;
};

/// What one run of `Compact_dijkstra_solver` leaves behind for the persistence
/// sweep, so that the sweep needs neither a sort, nor a rank array, nor a second
/// walk of the adjacency.  When vertex `u` is settled, its neighbours not yet
/// settled are exactly its neighbours that come after it in increasing distance,
/// hence before it in the superlevel filtration: they are recorded then, in
/// adjacency order, each undirected edge once.
struct Dijkstra_settle_record
{
  typedef Compact_graph::Index Index;
  // The arrays are kept at their largest size between runs; `size` entries are valid.
  std::size_t size = 0;             // number of settled vertices
  std::vector<Index> order;         // settled vertices, by settle time s
  std::vector<double> value;        // value[s]: distance of order[s]
  std::vector<Index> later_offsets; // neighbours of order[s] settled after it:
  std::vector<Index> later;         //   later[later_offsets[s] .. later_offsets[s + 1])
  const Dijkstra_vertex_state* state = nullptr; // by vertex; position - settled_base = settle time
  bool has_ties = false;            // two vertices settled with equal distances
};

/// Single-source shortest paths on a `Compact_graph`: Dijkstra with an indexed
/// 4-ary heap (decrease-key in place, so the heap never holds more than the
/// frontier).  It computes the same doubles as Boost.Graph's Dijkstra: each
/// distance is the minimum, over the neighbours settled before it, of the same
/// sums `d(u) + w(u, v)`, whatever the order of equal keys.  The graph is shared;
/// the heap and work arrays are per solver (one per thread).
class Compact_dijkstra_solver
{
  typedef Compact_graph::Index Index;
  typedef Dijkstra_vertex_state State;
  static constexpr Index settled_base = State::settled_base;
  static constexpr Index not_in_heap = State::not_in_heap;

  struct Distance_key
  {
    static double key(const State& s) { return s.distance; }
  };

  std::shared_ptr<const Compact_graph> m_graph;
  Indexed_four_ary_heap<Distance_key> m_heap;
  std::vector<State> m_state;
  Dijkstra_settle_record m_record;

public:
  explicit Compact_dijkstra_solver(std::shared_ptr<const Compact_graph> graph) : m_graph(std::move(graph)) {}

  std::size_t number_of_vertices() const { return m_graph->number_of_vertices(); }

  /// Distances by vertex index, `+infinity` where unreachable.  The settle
  /// record of the run is then `settle_record()`.
  void operator()(std::size_t source, std::vector<double>& distances)
  {
    run(source);
    copy_result(distances);
  }

  /// The distances of the last run, as `operator()` gives them.
  void copy_result(std::vector<double>& distances) const
  {
    const std::size_t n = number_of_vertices();
    distances.resize(n);
    for (std::size_t i = 0; i < n; ++i) distances[i] = m_state[i].distance;
  }

  /// One run from `source`; its result is `settle_record()`.
  void run(std::size_t source)
  {
    const std::size_t n = number_of_vertices();
    if (n >= not_in_heap) throw std::invalid_argument("the mesh has too many vertices (at most 2^31 - 2)");
    m_state.assign(n, State{std::numeric_limits<double>::infinity(), not_in_heap});
    m_heap.reserve(n);
    m_heap.clear();
    const Index* offsets = m_graph->offsets.data();
    const Index* targets = m_graph->targets.data();
    const double* weights = m_graph->weights.data();
    State* state = m_state.data();
    Dijkstra_settle_record& record = m_record;
    record.order.resize(n);
    record.value.resize(n);
    record.later_offsets.resize(n + 1);
    record.later.resize(m_graph->targets.size());
    Index* order = record.order.data();
    double* value = record.value.data();
    Index* later_offsets = record.later_offsets.data();
    Index* later = record.later.data();
    Index time = 0, recorded = 0;
    bool ties = false;
    double previous = -1; // distance settled last (distances are >= 0)

    state[source].distance = 0;
    m_heap.push(static_cast<Index>(source), state);
    while (!m_heap.empty()) {
      const Index u = m_heap.top();
      m_heap.pop(state);
      const double du = state[u].distance;
      ties |= du == previous;
      previous = du;
      state[u].position = settled_base + time;
      order[time] = u;
      value[time] = du;
      later_offsets[time] = recorded;
      ++time;
      for (Index k = offsets[u]; k < offsets[u + 1]; ++k) {
        const Index v = targets[k];
        State& sv = state[v];
        const Index pos = sv.position;
        // Appended, then kept only if not settled: no branch to mispredict.
        // A settled v needs no test below either: d(v) <= du <= du + w.
        later[recorded] = v;
        recorded += pos < settled_base;
        const double candidate = du + weights[k];
        if (candidate < sv.distance) {
          sv.distance = candidate;
          m_heap.push_or_decrease(v, pos != not_in_heap, state);
        }
      }
    }
    later_offsets[time] = recorded;
    record.size = time;
    record.state = state;
    record.has_ties = ties;
  }

  /// The settle record of the last run (valid until the next one).
  const Dijkstra_settle_record& settle_record() const { return m_record; }
};

} // namespace internal
} // namespace Topological_signatures_3
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIGNATURES_3_INTERNAL_COMPACT_DIJKSTRA_SOLVER_H
