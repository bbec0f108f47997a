// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_TOPOLOGICAL_SIGNATURES_3_INTERNAL_BASE_VERTEX_PIPELINE_H
#define CGAL_TOPOLOGICAL_SIGNATURES_3_INTERNAL_BASE_VERTEX_PIPELINE_H

#include <CGAL/Topological_signatures_3/Persistence_diagram.h>
#include <CGAL/Topological_signatures_3/internal/Distance_solver_selector.h>
#include <CGAL/Topological_signatures_3/internal/Superlevel_persistence_engine.h>
#include <CGAL/Topological_signatures_3/internal/mesh_checks.h>

#include <CGAL/boost/graph/iterator.h>

#include <cmath>
#include <cstddef>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {
namespace Topological_signatures_3 {
namespace internal {

/// Everything one base vertex needs, built once per mesh and reused from one
/// base vertex to the next: the distance solver, a compact adjacency (CSR) for
/// the persistence sweep, and the work arrays.  Memory is O(n + edges); no
/// n x n matrix is ever stored.
template <typename Graph, typename NamedParameters>
class Base_vertex_pipeline
{
public:
  typedef typename boost::graph_traits<Graph>::vertex_descriptor vertex_descriptor;
  typedef typename Get_distance_backend<NamedParameters>::type Backend;
  typedef Distance_solver_selector<Graph, Backend, NamedParameters> Selector;
  typedef typename Selector::type Solver;
  typedef typename Mesh_maps<Graph, NamedParameters>::Vertex_index_map Vertex_index_map;

private:
  const Graph& m_graph;
  Vertex_index_map m_vim;
  Solver m_solver;
  std::vector<std::size_t> m_offsets, m_neighbors; // CSR adjacency by vertex index
  Superlevel_persistence_engine m_engine;
  std::vector<double> m_distances;
  std::vector<std::size_t> m_order;

  static Solver make_solver(const Graph& g, Vertex_index_map vim, const NamedParameters& np)
  {
    auto vpm = parameters::choose_parameter(parameters::get_parameter(np, CGAL::internal_np::vertex_point),
                                            get_const_property_map(CGAL::vertex_point, g));
    check_finite_points(g, vpm, vim);
    return Selector::make(g, vpm, vim, np);
  }

public:
  Base_vertex_pipeline(const Graph& g, const NamedParameters& np)
    : m_graph(g),
      m_vim(CGAL::get_initialized_vertex_index_map(g, np)),
      m_solver(make_solver(g, m_vim, np))
  {
    const std::size_t n = num_vertices(g);
    m_offsets.assign(n + 1, 0);
    std::vector<vertex_descriptor> vertex_of(n);
    for (vertex_descriptor v : make_range(vertices(g))) vertex_of[get(m_vim, v)] = v;
    for (std::size_t i = 0; i < n; ++i) {
      for (auto e : make_range(out_edges(vertex_of[i], g))) {
        (void)e;
        ++m_offsets[i + 1];
      }
      m_offsets[i + 1] += m_offsets[i];
    }
    m_neighbors.reserve(m_offsets[n]);
    for (std::size_t i = 0; i < n; ++i)
      for (auto e : make_range(out_edges(vertex_of[i], g)))
        m_neighbors.push_back(static_cast<std::size_t>(get(m_vim, target(e, g))));
  }

  Vertex_index_map vertex_index_map() const { return m_vim; }
  std::size_t number_of_vertices() const { return m_offsets.size() - 1; }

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
    m_solver(source, m_distances, &m_order);
    return m_distances;
  }

  /// The diagram of the base vertex (SPEC section 2) appended to `out`.
  template <typename OutputIterator>
  OutputIterator diagram(std::size_t source, OutputIterator out)
  {
    m_order.clear();
    m_solver(source, m_distances, &m_order);
    if (m_order.empty()) { // the solver gives no settle order: sort
      for (std::size_t i = 0; i < m_distances.size(); ++i)
        if (std::isfinite(m_distances[i])) m_order.push_back(i);
      sort_superlevel_order(m_order, m_distances);
    } else {
      superlevel_order_from_increasing(m_order, m_distances);
    }
    const std::size_t* offsets = m_offsets.data();
    const std::size_t* neighbors = m_neighbors.data();
    return m_engine.run(m_order, m_distances, number_of_vertices(),
                        [offsets, neighbors](std::size_t i, auto&& visit) {
                          for (std::size_t k = offsets[i]; k < offsets[i + 1]; ++k) visit(neighbors[k]);
                        },
                        out);
  }
};

} // namespace internal
} // namespace Topological_signatures_3
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIGNATURES_3_INTERNAL_BASE_VERTEX_PIPELINE_H
