// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_TOPOLOGICAL_SIGNATURES_3_INTERNAL_BASE_VERTEX_PIPELINE_H
#define CGAL_TOPOLOGICAL_SIGNATURES_3_INTERNAL_BASE_VERTEX_PIPELINE_H

#include <CGAL/Topological_signatures_3/Persistence_diagram.h>
#include <CGAL/Topological_signatures_3/internal/Compact_graph.h>
#include <CGAL/Topological_signatures_3/internal/Distance_solver_selector.h>
#include <CGAL/Topological_signatures_3/internal/Multi_source_dijkstra_solver.h>
#include <CGAL/Topological_signatures_3/internal/Superlevel_order_sorter.h>
#include <CGAL/Topological_signatures_3/internal/Superlevel_persistence_engine.h>
#include <CGAL/Topological_signatures_3/internal/mesh_checks.h>

#include <cmath>
#include <cstddef>
#include <iterator>
#include <memory>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Topological_signatures_3 {
namespace internal {

/// Everything one base vertex needs, built once and reused from one base vertex
/// to the next: the distance solver, the compact adjacency (shared between the
/// pipelines of all threads) and the work arrays.  Memory is O(n + edges) per
/// pipeline; no n x n matrix is ever stored.
template <typename Graph, typename NamedParameters>
class Base_vertex_pipeline
{
public:
  typedef typename boost::graph_traits<Graph>::vertex_descriptor vertex_descriptor;
  typedef typename Get_distance_backend<NamedParameters>::type Backend;
  typedef Distance_solver_selector<Graph, Backend, NamedParameters> Selector;
  typedef typename Selector::type Solver;
  typedef typename Mesh_maps<Graph, NamedParameters>::Vertex_index_map Vertex_index_map;
  typedef typename Mesh_maps<Graph, NamedParameters>::Vertex_point_map Vertex_point_map;

  /// Whether base vertices are best computed in batches of nearby ones (see
  /// `prepare()`), and how many at most: the graph-distance backend runs them
  /// together with `Multi_source_dijkstra_solver`.
  static constexpr bool batches = std::is_same<Solver, Compact_dijkstra_solver>::value;
  static constexpr std::size_t batch_size = batches ? Multi_source_dijkstra_solver::lanes : 1;

private:
  Vertex_index_map m_vim;
  std::shared_ptr<const Compact_graph> m_graph;
  Solver m_solver;
  Superlevel_persistence_engine m_engine;
  Superlevel_order_sorter m_sorter;
  std::vector<double> m_distances;
  Persistence_diagram m_diagram;
  // The batch of the last prepare(), when it had several base vertices.
  Multi_source_dijkstra_solver m_batch;
  std::size_t m_batch_sources[batch_size];
  std::size_t m_batch_count = 0;

  const double* batch_lane(std::size_t source) const
  {
    for (std::size_t k = 0; k < m_batch_count; ++k)
      if (m_batch_sources[k] == source) return m_batch.lane(k);
    return nullptr;
  }

  // The sweep of any distances: sorted, then on the compact adjacency.
  template <typename OutputIterator>
  OutputIterator sorted_diagram(const double* distances, OutputIterator out)
  {
    const std::vector<Compact_graph::Index>& order = m_sorter(distances, number_of_vertices());
    return m_engine.run(order, m_sorter.sorted_values(), *m_graph, out);
  }

  static Vertex_point_map point_map(const Graph& g, const NamedParameters& np)
  {
    // The graph's own point map is only looked up when none is given.
    if constexpr (parameters::is_default_parameter<NamedParameters, CGAL::internal_np::vertex_point_t>::value)
      return get_const_property_map(CGAL::vertex_point, g);
    else
      return parameters::get_parameter(np, CGAL::internal_np::vertex_point);
  }

  static std::shared_ptr<const Compact_graph> checked_compact_graph(const Graph& g, Vertex_index_map vim,
                                                                    const NamedParameters& np)
  {
    check_finite_points(g, point_map(g, np), vim);
    return make_compact_graph<Backend>(g, point_map(g, np), vim, np);
  }

  static Solver replica(const Solver& first, const Graph& g, const NamedParameters& np, Vertex_index_map vim,
                        std::shared_ptr<const Compact_graph> graph)
  {
    if constexpr (std::is_copy_constructible<Solver>::value)
      return first;
    else
      return Selector::make(g, point_map(g, np), vim, np, graph);
  }

  // The sweep on a settle record without ties: rank r is settle time m - 1 - r.
  template <typename OutputIterator>
  OutputIterator settled_diagram(const Dijkstra_settle_record& record, OutputIterator out)
  {
    typedef Compact_graph::Index Index;
    const std::size_t m = record.size;
    const Index* order = record.order.data();
    const double* value = record.value.data();
    const Index* later_offsets = record.later_offsets.data();
    const Index* later = record.later.data();
    const Dijkstra_vertex_state* state = record.state;
    // A vertex settled at time s has position s + settled_base and rank m - 1 - s.
    const Index last = static_cast<Index>(m - 1) + Dijkstra_vertex_state::settled_base;
    return m_engine.sweep(
        m, [=](std::size_t r) { return static_cast<std::size_t>(order[m - 1 - r]); },
        [=](std::size_t r) { return value[m - 1 - r]; },
        [=](std::size_t r, auto&& visit) {
          const std::size_t s = m - 1 - r;
          for (Index k = later_offsets[s]; k < later_offsets[s + 1]; ++k) visit(last - state[later[k]].position);
        },
        out);
  }

public:
  Base_vertex_pipeline(const Graph& g, const NamedParameters& np)
    : m_vim(CGAL::get_initialized_vertex_index_map(g, np)),
      m_graph(checked_compact_graph(g, m_vim, np)),
      m_solver(Selector::make(g, point_map(g, np), m_vim, np, m_graph)),
      m_batch(m_graph)
  {}

  /// A pipeline for another thread, made from a first one: it shares the compact
  /// adjacency and what the solver can share (a copy of a solver shares its
  /// read-only parts: the heat method's factorizations, the edge lengths).
  Base_vertex_pipeline(const Base_vertex_pipeline& first, const Graph& g, const NamedParameters& np)
    : m_vim(first.m_vim), m_graph(first.m_graph), m_solver(replica(first.m_solver, g, np, first.m_vim, first.m_graph)),
      m_batch(first.m_graph)
  {}

  std::shared_ptr<const Compact_graph> compact_graph() const { return m_graph; }
  Vertex_index_map vertex_index_map() const { return m_vim; }
  std::size_t number_of_vertices() const { return m_graph->number_of_vertices(); }

  std::size_t index_of(vertex_descriptor v) const
  {
    const std::size_t i = static_cast<std::size_t>(get(m_vim, v));
    if (i >= number_of_vertices())
      throw std::invalid_argument("base vertex " + std::to_string(i) + " is not a vertex of the mesh");
    return i;
  }

  /// Computes the base vertices `sources[0 .. count)` (vertex indices, at most
  /// `batch_size`, best neighbours on the mesh) together, when the backend
  /// batches; `distances()` and `diagram()` of these base vertices then read the
  /// results, which are the same as those of single runs, bit for bit.
  void prepare(const std::size_t* sources, std::size_t count)
  {
    m_batch_count = 0;
    if constexpr (batches) {
      if (count < 2) return; // one source: the single-source kernel and its settle record
      if (count > batch_size) throw std::invalid_argument("too many base vertices for one batch");
      Compact_graph::Index index[batch_size];
      for (std::size_t k = 0; k < count; ++k) {
        if (sources[k] >= number_of_vertices())
          throw std::invalid_argument("base vertex " + std::to_string(sources[k]) + " is not a vertex of the mesh");
        index[k] = static_cast<Compact_graph::Index>(sources[k]);
        m_batch_sources[k] = sources[k];
      }
      m_batch.run(index, count);
      m_batch_count = count;
    }
  }

  /// Distances from the base vertex, by vertex index; `+infinity` where unreachable.
  const std::vector<double>& distances(std::size_t source)
  {
    if (const double* lane = batch_lane(source))
      m_distances.assign(lane, lane + number_of_vertices());
    else
      m_solver(source, m_distances); // the settle order is only needed by diagram()
    return m_distances;
  }

  /// The diagram of the base vertex (SPEC section 2) appended to `out`; when
  /// `distances` is given, it also receives the distances of the same run.
  template <typename OutputIterator>
  OutputIterator diagram(std::size_t source, OutputIterator out, std::vector<double>* distances = nullptr)
  {
    if (const double* lane = batch_lane(source)) {
      if (distances) distances->assign(lane, lane + number_of_vertices());
      return sorted_diagram(lane, out);
    }
    if constexpr (std::is_same<Solver, Compact_dijkstra_solver>::value) {
      m_solver.run(source);
      if (distances) m_solver.copy_result(*distances);
      const Dijkstra_settle_record& record = m_solver.settle_record();
      // Without equal distances, the filtration is the settle order reversed,
      // and the earlier neighbours of a vertex are those the solver recorded.
      if (!record.has_ties) return settled_diagram(record, out);
      m_solver.copy_result(m_distances); // rare: sort, for the runs of equal distances
    } else {
      m_solver(source, m_distances);
      if (distances) *distances = m_distances;
    }
    return sorted_diagram(m_distances.data(), out);
  }

  /// The diagram of the base vertex, in a buffer of the pipeline that the next
  /// call overwrites; `distances`, when given, as above.
  const Persistence_diagram& diagram(std::size_t source, std::vector<double>* distances = nullptr)
  {
    m_diagram.clear();
    diagram(source, std::back_inserter(m_diagram), distances);
    return m_diagram;
  }
};

} // namespace internal
} // namespace Topological_signatures_3
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIGNATURES_3_INTERNAL_BASE_VERTEX_PIPELINE_H
