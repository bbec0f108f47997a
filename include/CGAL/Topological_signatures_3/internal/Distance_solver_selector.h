// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_TOPOLOGICAL_SIGNATURES_3_INTERNAL_DISTANCE_SOLVER_SELECTOR_H
#define CGAL_TOPOLOGICAL_SIGNATURES_3_INTERNAL_DISTANCE_SOLVER_SELECTOR_H

#include <CGAL/Topological_signatures_3/distance_backends.h>
#include <CGAL/Topological_signatures_3/internal/Compact_dijkstra_solver.h>
#include <CGAL/Topological_signatures_3/internal/Compact_graph.h>
#include <CGAL/Topological_signatures_3/internal/Dijkstra_distance_solver.h>
#include <CGAL/Topological_signatures_3/internal/Exact_geodesic_distance_solver.h>
#include <CGAL/Topological_signatures_3/internal/Heat_method_distance_solver.h>
#include <CGAL/Topological_signatures_3/parameters.h>

#include <CGAL/boost/graph/named_params_helper.h>

#include <memory>
#include <type_traits>

namespace CGAL {
namespace Topological_signatures_3 {
namespace internal {

/// The backend tag chosen by the `distance_backend` named parameter.
template <typename NamedParameters>
struct Get_distance_backend
{
  typedef typename CGAL::internal_np::Lookup_named_param_def<internal_np::distance_backend_t, NamedParameters,
                                                             Dijkstra_distance>::type type;
};

template <typename Graph, typename NamedParameters>
struct Mesh_maps
{
  typedef typename CGAL::GetVertexPointMap<Graph, NamedParameters>::const_type Vertex_point_map;
  typedef typename CGAL::GetInitializedVertexIndexMap<Graph, NamedParameters>::const_type Vertex_index_map;
};

/// The compact adjacency of the mesh with the edge weights of the Dijkstra
/// backends: the `edge_weight_map` named parameter, else the Euclidean length
/// (computed as in `euclidean_edge_lengths()`, so that both Dijkstra backends
/// see the same doubles).  The other backends measure the surface themselves:
/// their compact graph only serves the persistence sweep, and its weights are 0.
template <typename Backend, typename Graph, typename VertexPointMap, typename VertexIndexMap, typename NamedParameters>
std::shared_ptr<const Compact_graph> make_compact_graph(const Graph& g, VertexPointMap vpm, VertexIndexMap vim,
                                                        const NamedParameters& np)
{
  constexpr bool graph_distance =
      std::is_same<Backend, Dijkstra_distance>::value || std::is_same<Backend, Boost_dijkstra_distance>::value;
  if constexpr (!graph_distance) {
    return std::make_shared<const Compact_graph>(g, vim, [](const auto&) { return 0.; });
  } else if constexpr (parameters::is_default_parameter<NamedParameters, internal_np::edge_weight_t>::value) {
    return std::make_shared<const Compact_graph>(g, vim, [&](const auto& e) {
      return euclidean_length(get(vpm, source(e, g)), get(vpm, target(e, g)));
    });
  } else {
    auto weights = parameters::get_parameter(np, internal_np::edge_weight);
    return std::make_shared<const Compact_graph>(g, vim, [&](const auto& e) { return get(weights, e); });
  }
}

/// Maps a backend tag to its solver type, and builds a solver from the named
/// parameters and the mesh's compact adjacency (one solver per thread).
template <typename Graph, typename Backend, typename NamedParameters>
struct Distance_solver_selector;

template <typename Graph, typename NamedParameters>
struct Distance_solver_selector<Graph, Dijkstra_distance, NamedParameters>
{
  typedef typename Mesh_maps<Graph, NamedParameters>::Vertex_point_map Vertex_point_map;
  typedef typename Mesh_maps<Graph, NamedParameters>::Vertex_index_map Vertex_index_map;
  typedef Compact_dijkstra_solver type;

  static type make(const Graph&, Vertex_point_map, Vertex_index_map, const NamedParameters&,
                   std::shared_ptr<const Compact_graph> compact)
  {
    return type(std::move(compact));
  }
};

template <typename Graph, typename NamedParameters>
struct Distance_solver_selector<Graph, Boost_dijkstra_distance, NamedParameters>
{
  typedef typename Mesh_maps<Graph, NamedParameters>::Vertex_index_map Vertex_index_map;
  typedef typename boost::property_map<Graph, CGAL::dynamic_edge_property_t<double> >::const_type Default_weights;
  typedef typename CGAL::internal_np::Lookup_named_param_def<internal_np::edge_weight_t, NamedParameters,
                                                             Default_weights>::type Edge_weight_map;
  typedef Dijkstra_distance_solver<Graph, Vertex_index_map, Edge_weight_map> type;

  template <typename VertexPointMap>
  static type make(const Graph& g, VertexPointMap vpm, Vertex_index_map vim, const NamedParameters& np,
                   std::shared_ptr<const Compact_graph>)
  {
    if constexpr (parameters::is_default_parameter<NamedParameters, internal_np::edge_weight_t>::value)
      return type(g, vim, euclidean_edge_lengths(g, vpm));
    else
      return type(g, vim, parameters::get_parameter(np, internal_np::edge_weight));
  }
};

template <typename Graph, typename NamedParameters>
struct Distance_solver_selector<Graph, Exact_geodesic_distance, NamedParameters>
{
  typedef typename Mesh_maps<Graph, NamedParameters>::Vertex_point_map Vertex_point_map;
  typedef typename Mesh_maps<Graph, NamedParameters>::Vertex_index_map Vertex_index_map;
  typedef typename CGAL::GetInitializedHalfedgeIndexMap<Graph, NamedParameters>::const_type Halfedge_index_map;
  typedef typename CGAL::GetInitializedFaceIndexMap<Graph, NamedParameters>::const_type Face_index_map;
  typedef Exact_geodesic_distance_solver<Graph, Vertex_point_map, Vertex_index_map, Halfedge_index_map, Face_index_map>
      type;

  static type make(const Graph& g, Vertex_point_map vpm, Vertex_index_map vim, const NamedParameters& np,
                   std::shared_ptr<const Compact_graph>)
  {
    return type(g, vpm, vim, CGAL::get_initialized_halfedge_index_map(g, np),
                CGAL::get_initialized_face_index_map(g, np));
  }
};

template <typename Graph, typename Mode, typename NamedParameters>
struct Distance_solver_selector<Graph, Heat_method_distance<Mode>, NamedParameters>
{
  typedef typename Mesh_maps<Graph, NamedParameters>::Vertex_point_map Vertex_point_map;
  typedef typename Mesh_maps<Graph, NamedParameters>::Vertex_index_map Vertex_index_map;
  typedef Heat_method_distance_solver<Graph, Mode, Vertex_point_map, Vertex_index_map> type;

  static type make(const Graph& g, Vertex_point_map vpm, Vertex_index_map vim, const NamedParameters&,
                   std::shared_ptr<const Compact_graph>)
  {
    return type(g, vpm, vim);
  }
};

} // namespace internal
} // namespace Topological_signatures_3
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIGNATURES_3_INTERNAL_DISTANCE_SOLVER_SELECTOR_H
