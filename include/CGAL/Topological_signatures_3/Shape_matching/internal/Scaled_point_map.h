// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_TOPOLOGICAL_SIGNATURES_3_SHAPE_MATCHING_INTERNAL_SCALED_POINT_MAP_H
#define CGAL_TOPOLOGICAL_SIGNATURES_3_SHAPE_MATCHING_INTERNAL_SCALED_POINT_MAP_H

#include <boost/property_map/property_map.hpp>

namespace CGAL {
namespace Topological_signatures_3 {
namespace internal {

/// The points of a vertex point map multiplied by `factor` (a scaling about the
/// origin), computed when read: the unit-area shape without a copy of the mesh,
/// whose vertex descriptors would not be the keys of the user's maps.  The
/// coordinates are those `scaled_copy()` stores, to the last bit.
template <typename VertexPointMap>
struct Scaled_point_map
{
  typedef typename boost::property_traits<VertexPointMap>::key_type key_type;
  typedef typename boost::property_traits<VertexPointMap>::value_type value_type;
  typedef value_type reference;
  typedef boost::readable_property_map_tag category;

  VertexPointMap points;
  double factor;

  Scaled_point_map(VertexPointMap points, double factor) : points(points), factor(factor) {}

  friend value_type get(const Scaled_point_map& map, const key_type& v)
  {
    const value_type q = get(map.points, v);
    return value_type(q.x() * map.factor, q.y() * map.factor, q.z() * map.factor);
  }
};

} // namespace internal
} // namespace Topological_signatures_3
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIGNATURES_3_SHAPE_MATCHING_INTERNAL_SCALED_POINT_MAP_H
