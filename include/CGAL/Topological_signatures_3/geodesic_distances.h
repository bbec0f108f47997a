// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_TOPOLOGICAL_SIGNATURES_3_GEODESIC_DISTANCES_H
#define CGAL_TOPOLOGICAL_SIGNATURES_3_GEODESIC_DISTANCES_H

#include <CGAL/Topological_signatures_3/internal/Base_vertex_pipeline.h>
#include <CGAL/Topological_signatures_3/parameters.h>

#include <CGAL/boost/graph/iterator.h>

namespace CGAL {
namespace Topological_signatures_3 {

/// \ingroup PkgTopologicalSignatures3Ref
/// Computes the distance function `f_x` of a base vertex `x` (SPEC section 1):
/// the distance from `source` to every vertex, written to `distance_map`;
/// `+infinity` for the vertices of other connected components.
///
/// \tparam Graph a model of `VertexListGraph`, `EdgeListGraph` and
///         `IncidenceGraph` with vertex points; the exact and heat backends need a
///         triangle mesh (`FaceListGraph`, `HalfedgeListGraph`).
/// \tparam VertexDistanceMap a `WritablePropertyMap` from vertices to `double`.
/// \param np optional named parameters:
///   - `distance_backend`: `Dijkstra_distance()` (default), `Exact_geodesic_distance()`
///     or `Heat_method_distance<Mode>()`;
///   - `vertex_point_map`, `vertex_index_map` (CGAL's defaults);
///   - `edge_weight_map` (Dijkstra only): a `ReadablePropertyMap` from edges to a
///     non-negative number, the Euclidean length by default.
/// \throws std::invalid_argument for a non-finite coordinate, a negative or
///         non-finite weight, or a mesh the backend cannot take (see the backends).
template <typename Graph, typename VertexDistanceMap, typename CGAL_NP_TEMPLATE_PARAMETERS>
void geodesic_distances(const Graph& g, typename boost::graph_traits<Graph>::vertex_descriptor source,
                        VertexDistanceMap distance_map, const CGAL_NP_CLASS& np = parameters::default_values())
{
  internal::Base_vertex_pipeline<Graph, CGAL_NP_CLASS> pipeline(g, np);
  const std::vector<double>& d = pipeline.distances(pipeline.index_of(source));
  auto vim = pipeline.vertex_index_map();
  for (auto v : make_range(vertices(g))) put(distance_map, v, d[get(vim, v)]);
}

} // namespace Topological_signatures_3
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIGNATURES_3_GEODESIC_DISTANCES_H
