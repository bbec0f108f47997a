// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_TOPOLOGICAL_SIGNATURES_3_PERSISTENCE_DIAGRAM_H
#define CGAL_TOPOLOGICAL_SIGNATURES_3_PERSISTENCE_DIAGRAM_H

#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

namespace CGAL {
namespace Topological_signatures_3 {
namespace internal {

/// `(death - birth) / 2`, without overflowing where the difference exceeds the
/// largest double but its half does not (birth -1e308, death 1e308); the same
/// double as `(death - birth) / 2` everywhere else.
inline double half_difference(double birth, double death)
{
  const double difference = death - birth;
  return std::isinf(difference) && std::isfinite(birth) && std::isfinite(death) ? death / 2 - birth / 2
                                                                                : difference / 2;
}

} // namespace internal

/// \ingroup PkgTopologicalSignatures3Ref
/// A point of a 0-dimensional persistence diagram, in the convention of the
/// geodesic balls (SPEC section 2): the hole appears at radius `birth` (the value
/// at the saddle vertex) and is filled at radius `death` (the value at the peak
/// vertex), so `birth <= death`.  The essential point of a component has
/// `death == +infinity`, `birth` the maximum of the function on the component
/// (for a base vertex, its eccentricity), and no saddle.  The diagrams computed
/// by the package never hold points with `birth == death`; `signature_vector()`
/// and `bottleneck_distance()` read `birth` and `death` only.
struct Persistence_point
{
  /// Value of an index that names no vertex (the saddle of an essential point).
  static constexpr std::size_t no_vertex = std::numeric_limits<std::size_t>::max();

  /// `f(s)`, the value at the saddle; for an essential point, the maximum of `f` on the component.
  double birth = 0;
  /// `f(p)`, the value at the peak; `+infinity` for an essential point.
  double death = 0;
  /// Index (in the vertex index map) of the vertex where the component died.
  std::size_t saddle = no_vertex;
  /// Index of the highest vertex of the component (its representative, first in
  /// the filtration order).
  std::size_t peak = no_vertex;

  /// Whether `death == +infinity`.
  bool is_essential() const { return death == std::numeric_limits<double>::infinity(); }
  /// The l-infinity distance to the diagonal, `(death - birth) / 2`; `+infinity` when essential.
  double distance_to_diagonal() const { return internal::half_difference(birth, death); }
};

/// \relates Persistence_point
/// Compares the four fields `birth`, `death`, `saddle` and `peak`.
inline bool operator==(const Persistence_point& a, const Persistence_point& b)
{
  return a.birth == b.birth && a.death == b.death && a.saddle == b.saddle && a.peak == b.peak;
}
/// \relates Persistence_point
/// The negation of `operator==()`.
inline bool operator!=(const Persistence_point& a, const Persistence_point& b) { return !(a == b); }

/// \ingroup PkgTopologicalSignatures3Ref
/// A persistence diagram: its points in the order in which the filtration
/// creates them: the finite points in the order in which their components die
/// (by position of the saddle in the filtration order: decreasing saddle value,
/// ties by vertex index), then the essential points, one per connected component
/// of the filtration, in the filtration order of their peaks.  A diagram of a
/// base vertex has exactly one essential point, last.  Every function of the
/// package that reads a diagram depends only on the multiset of its points.
typedef std::vector<Persistence_point> Persistence_diagram;

} // namespace Topological_signatures_3
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIGNATURES_3_PERSISTENCE_DIAGRAM_H
