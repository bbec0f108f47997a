// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_TOPOLOGICAL_SIGNATURES_3_INTERNAL_EUCLIDEAN_LENGTH_H
#define CGAL_TOPOLOGICAL_SIGNATURES_3_INTERNAL_EUCLIDEAN_LENGTH_H

#include <CGAL/number_utils.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace CGAL {
namespace Topological_signatures_3 {
namespace internal {

/// The length of a segment, in double whatever the kernel: one formula for every
/// backend and every check, so that they all see the same edge lengths to the last bit.
template <typename Point>
double euclidean_length(const Point& p, const Point& q)
{
  double d[3], s = 0;
  for (int c = 0; c < 3; ++c) {
    d[c] = CGAL::to_double(p[c]) - CGAL::to_double(q[c]);
    s += d[c] * d[c];
  }
  if (s >= (std::numeric_limits<double>::min)() || (d[0] == 0 && d[1] == 0 && d[2] == 0))
    return std::sqrt(s);
  // The squares underflowed (an edge shorter than about 1e-154): the length
  // from the differences divided by the largest, whose squares do not.
  const double largest = (std::max)({std::abs(d[0]), std::abs(d[1]), std::abs(d[2])});
  s = 0;
  for (int c = 0; c < 3; ++c) s += (d[c] / largest) * (d[c] / largest);
  return largest * std::sqrt(s);
}

} // namespace internal
} // namespace Topological_signatures_3
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIGNATURES_3_INTERNAL_EUCLIDEAN_LENGTH_H
