// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_TOPOLOGICAL_SIGNATURES_3_SEGMENTATION_INTERNAL_POINT_GRID_H
#define CGAL_TOPOLOGICAL_SIGNATURES_3_SEGMENTATION_INTERNAL_POINT_GRID_H

// A uniform hash grid of 3D points for fixed-radius ball queries: the cells
// have the size of the radius, so a ball meets at most 27 of them (more when
// the query radius is larger than the cell).

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace CGAL {
namespace Topological_signatures_3 {
namespace internal {

template <typename Point>
class Point_grid
{
  const std::vector<Point>& m_points;
  double m_cell;
  std::unordered_map<std::uint64_t, std::vector<std::size_t> > m_cells;

  // Clamped, so that a far point (an isolated vertex far from the surface)
  // does not overflow the conversion, nor the query loops around it.
  std::int64_t coordinate(double x) const
  {
    const double limit = 4e18, c = std::floor(x / m_cell);
    return static_cast<std::int64_t>(c > -limit ? (c < limit ? c : limit) : -limit);
  }
  static std::uint64_t key(std::int64_t i, std::int64_t j, std::int64_t k)
  {
    // 21 bits per axis: enough for any grid these radii make of a unit-area mesh.
    const std::uint64_t mask = (std::uint64_t(1) << 21) - 1;
    return ((std::uint64_t(i) & mask) << 42) | ((std::uint64_t(j) & mask) << 21) | (std::uint64_t(k) & mask);
  }

public:
  /// Indexes `points[i]` for every `i` of `subset`.
  Point_grid(const std::vector<Point>& points, const std::vector<std::size_t>& subset, double cell)
      : m_points(points), m_cell(cell)
  {
    for (std::size_t i : subset)
      m_cells[key(coordinate(points[i].x()), coordinate(points[i].y()), coordinate(points[i].z()))].push_back(i);
  }

  /// The indexed points within `radius` of `q` (closed ball), in no given order.
  void ball(const Point& q, double radius, std::vector<std::size_t>& out) const
  {
    out.clear();
    const std::int64_t reach = static_cast<std::int64_t>(std::ceil(radius / m_cell));
    const std::int64_t ci = coordinate(q.x()), cj = coordinate(q.y()), ck = coordinate(q.z());
    const double r2 = radius * radius;
    for (std::int64_t i = ci - reach; i <= ci + reach; ++i)
      for (std::int64_t j = cj - reach; j <= cj + reach; ++j)
        for (std::int64_t k = ck - reach; k <= ck + reach; ++k) {
          auto cell = m_cells.find(key(i, j, k));
          if (cell == m_cells.end()) continue;
          for (std::size_t p : cell->second) {
            const double dx = m_points[p].x() - q.x(), dy = m_points[p].y() - q.y(), dz = m_points[p].z() - q.z();
            if (dx * dx + dy * dy + dz * dz <= r2) out.push_back(p);
          }
        }
  }
};

} // namespace internal
} // namespace Topological_signatures_3
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIGNATURES_3_SEGMENTATION_INTERNAL_POINT_GRID_H
