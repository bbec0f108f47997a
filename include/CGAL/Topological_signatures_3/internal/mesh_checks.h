// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_TOPOLOGICAL_SIGNATURES_3_INTERNAL_MESH_CHECKS_H
#define CGAL_TOPOLOGICAL_SIGNATURES_3_INTERNAL_MESH_CHECKS_H

#include <CGAL/Topological_signatures_3/internal/euclidean_length.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/number_utils.h>

#include <cmath>
#include <cstddef>
#include <sstream>
#include <stdexcept>
#include <string>

namespace CGAL {
namespace Topological_signatures_3 {
namespace internal {

/// The largest coordinate magnitude accepted: squared differences of such
/// coordinates, and their sums along paths, stay far from overflow.
constexpr double largest_coordinate = 1e150;

/// Throws `std::invalid_argument` naming the first vertex whose point has a NaN
/// or infinite coordinate, which makes every distance meaningless, or one beyond
/// `largest_coordinate` in magnitude, whose squared lengths would overflow.
template <typename Graph, typename VertexPointMap, typename VertexIndexMap>
void check_finite_points(const Graph& g, VertexPointMap vpm, VertexIndexMap vim)
{
  for (auto v : make_range(vertices(g))) {
    const auto& p = get(vpm, v);
    for (int c = 0; c < 3; ++c) {
      const double x = CGAL::to_double(p[c]);
      if (!std::isfinite(x) || std::abs(x) > largest_coordinate) {
        std::ostringstream message;
        message << "vertex " << get(vim, v) << " has a " << (std::isfinite(x) ? "coordinate too large" : "non-finite coordinate")
                << " (" << x << ")";
        if (std::isfinite(x)) message << ": beyond 1e150 in magnitude, squared lengths overflow; rescale the mesh";
        throw std::invalid_argument(message.str());
      }
    }
  }
}

/// Edge lengths accepted by the exact and heat backends, whose computations
/// raise lengths to the fourth power (squared areas, products of squared
/// lengths): within these bounds no such product overflows or underflows.
constexpr double shortest_surface_edge = 1e-60, longest_surface_edge = 1e60;

/// Throws `std::invalid_argument` unless the mesh is made of non-degenerate
/// triangles: the exact and heat backends need them (`what` names the backend).
template <typename TriangleMesh, typename VertexPointMap>
void check_nondegenerate_triangle_mesh(const TriangleMesh& tm, VertexPointMap vpm, const std::string& what)
{
  typedef typename boost::property_traits<VertexPointMap>::value_type Point;
  typedef typename CGAL::Kernel_traits<Point>::Kernel Kernel;
  std::size_t f_index = 0;
  for (auto f : make_range(faces(tm))) {
    auto h = halfedge(f, tm);
    if (next(next(next(h, tm), tm), tm) != h) {
      std::ostringstream message;
      message << what << " needs a triangle mesh, and face " << f_index << " is not a triangle";
      throw std::invalid_argument(message.str());
    }
    const Point& a = get(vpm, source(h, tm));
    const Point& b = get(vpm, target(h, tm));
    const Point& c = get(vpm, target(next(h, tm), tm));
    if (typename Kernel::Collinear_3()(a, b, c)) {
      std::ostringstream message;
      message << what << " needs non-degenerate triangles, and face " << f_index
              << " has zero area (use the Dijkstra backend, or repair the mesh)";
      throw std::invalid_argument(message.str());
    }
    for (auto e : {h, next(h, tm), prev(h, tm)}) {
      const double length = euclidean_length(get(vpm, source(e, tm)), get(vpm, target(e, tm)));
      if (!(length >= shortest_surface_edge && length <= longest_surface_edge)) {
        std::ostringstream message;
        message << what << " needs edge lengths between 1e-60 and 1e60 (it raises them to the fourth power), and "
                << "an edge of face " << f_index << " has length " << length
                << " (rescale the mesh, or use the Dijkstra backend)";
        throw std::invalid_argument(message.str());
      }
    }
    ++f_index;
  }
}

} // namespace internal
} // namespace Topological_signatures_3
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIGNATURES_3_INTERNAL_MESH_CHECKS_H
