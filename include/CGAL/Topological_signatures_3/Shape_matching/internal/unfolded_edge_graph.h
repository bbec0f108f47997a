// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_TOPOLOGICAL_SIGNATURES_3_SHAPE_MATCHING_INTERNAL_UNFOLDED_EDGE_GRAPH_H
#define CGAL_TOPOLOGICAL_SIGNATURES_3_SHAPE_MATCHING_INTERNAL_UNFOLDED_EDGE_GRAPH_H

#include <CGAL/Topological_signatures_3/internal/Compact_graph.h>
#include <CGAL/Topological_signatures_3/internal/euclidean_length.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <utility>
#include <vector>

namespace CGAL {
namespace Topological_signatures_3 {
namespace internal {

/// The edges of a triangle mesh plus, for each interior edge `ab` with opposite
/// vertices `c` and `d`, the edge `cd` whose length is the straight segment in the
/// two triangles unfolded into the plane, when that segment crosses `ab` (then it
/// is a path on the surface).  Dijkstra on this graph overestimates geodesic
/// distances much less than on the edges alone.  Weights checked by `Compact_graph`
/// (a NaN length is refused, not left to make vertices unreachable).
template <typename TriangleMesh, typename NamedParameters>
std::shared_ptr<const Compact_graph> unfolded_edge_graph(const TriangleMesh& mesh, const NamedParameters& np)
{
  const auto vpm = parameters::choose_parameter(parameters::get_parameter(np, ::CGAL::internal_np::vertex_point),
                                                get_const_property_map(vertex_point, mesh));
  const auto vim = CGAL::get_initialized_vertex_index_map(mesh, np);
  const std::size_t n = static_cast<std::size_t>(num_vertices(mesh));
  auto length = [&](auto u, auto v) { return euclidean_length(get(vpm, u), get(vpm, v)); };
  std::vector<std::vector<std::pair<std::size_t, double>>> adjacency(n);
  auto add = [&](auto u, auto v, double w) {
    const std::size_t i = static_cast<std::size_t>(get(vim, u)), j = static_cast<std::size_t>(get(vim, v));
    adjacency[i].emplace_back(j, w);
    adjacency[j].emplace_back(i, w);
  };
  for (auto e : make_range(edges(mesh))) {
    const auto h = halfedge(e, mesh);
    const auto a = source(h, mesh), b = target(h, mesh);
    const double ab = length(a, b);
    add(a, b, ab);
    if (is_border_edge(h, mesh)) continue;
    const auto c = target(next(h, mesh), mesh), d = target(next(opposite(h, mesh), mesh), mesh);
    if (c == d) continue;
    // Unfold: a = (0, 0), b = (ab, 0), c above the axis, d below it.
    const double ac = length(a, c), bc = length(b, c), ad = length(a, d), bd = length(b, d);
    if (!(ab > 0)) continue;
    const double cx = (ac * ac - bc * bc + ab * ab) / (2 * ab), dx = (ad * ad - bd * bd + ab * ab) / (2 * ab);
    const double cy = std::sqrt(std::max(0., ac * ac - cx * cx)), dy = -std::sqrt(std::max(0., ad * ad - dx * dx));
    if (!(cy > 0) || !(dy < 0)) continue;
    const double x = cx + (dx - cx) * cy / (cy - dy); // where cd crosses the axis
    if (x <= 0 || x >= ab) continue;
    add(c, d, std::sqrt((cx - dx) * (cx - dx) + (cy - dy) * (cy - dy)));
  }
  return std::make_shared<const Compact_graph>(adjacency);
}

} // namespace internal

} // namespace Topological_signatures_3
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIGNATURES_3_SHAPE_MATCHING_INTERNAL_UNFOLDED_EDGE_GRAPH_H
