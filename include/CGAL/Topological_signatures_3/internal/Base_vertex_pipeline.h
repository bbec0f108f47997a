// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_TOPOLOGICAL_SIGNATURES_3_INTERNAL_BASE_VERTEX_PIPELINE_H
#define CGAL_TOPOLOGICAL_SIGNATURES_3_INTERNAL_BASE_VERTEX_PIPELINE_H

#include <CGAL/Topological_signatures_3/Persistence_diagram.h>
#include <CGAL/Topological_signatures_3/internal/Compact_graph.h>
#include <CGAL/Topological_signatures_3/internal/Distance_solver_selector.h>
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

private:
  Vertex_index_map m_vim;
  std::shared_ptr<const Compact_graph> m_graph;
  Solver m_solver;
  Superlevel_persistence_engine m_engine;
  std::vector<double> m_distances;
  std::vector<std::size_t> m_order;
  Persistence_diagram m_diagram;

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
      m_solver(Selector::make(g, point_map(g, np), m_vim, np, m_graph))
  {}

  /// A pipeline for another thread, made from a first one: it shares the compact
  /// adjacency and what the solver can share (a copy of a solver shares its
  /// read-only parts: the heat method's factorizations, the edge lengths).
  Base_vertex_pipeline(const Base_vertex_pipeline& first, const Graph& g, const NamedParameters& np)
    : m_vim(first.m_vim), m_graph(first.m_graph), m_solver(replica(first.m_solver, g, np, first.m_vim, first.m_graph))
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

  /// Distances from the base vertex, by vertex index; `+infinity` where unreachable.
  const std::vector<double>& distances(std::size_t source)
  {
    m_solver(source, m_distances); // the settle order is only needed by diagram()
    return m_distances;
  }

  /// The diagram of the base vertex (SPEC section 2) appended to `out`; when
  /// `distances` is given, it also receives the distances of the same run.
  template <typename OutputIterator>
  OutputIterator diagram(std::size_t source, OutputIterator out, std::vector<double>* distances = nullptr)
  {
    if constexpr (std::is_same<Solver, Compact_dijkstra_solver>::value) {
      m_solver.run(source);
      if (distances) m_solver.copy_result(*distances);
      const Dijkstra_settle_record& record = m_solver.settle_record();
      // Without equal distances, the filtration is the settle order reversed,
      // and the earlier neighbours of a vertex are those the solver recorded.
      if (!record.has_ties) return settled_diagram(record, out);
      m_solver.copy_result(m_distances, &m_order); // rare: sort the runs of equal distances
    } else {
      m_order.clear();
      m_solver(source, m_distances, &m_order);
      if (distances) *distances = m_distances;
    }
    if (m_order.empty()) { // the solver gives no settle order: sort
      for (std::size_t i = 0; i < m_distances.size(); ++i)
        if (std::isfinite(m_distances[i])) m_order.push_back(i);
      sort_superlevel_order(m_order, m_distances);
    } else {
      superlevel_order_from_increasing(m_order, m_distances);
    }
    const Compact_graph::Index* offsets = m_graph->offsets.data();
    const Compact_graph::Index* targets = m_graph->targets.data();
    return m_engine.run(m_order, m_distances, number_of_vertices(),
                        [offsets, targets](std::size_t i, auto&& visit) {
                          for (Compact_graph::Index k = offsets[i]; k < offsets[i + 1]; ++k) visit(targets[k]);
                        },
                        out);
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
