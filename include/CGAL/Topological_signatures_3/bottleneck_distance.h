// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_TOPOLOGICAL_SIGNATURES_3_BOTTLENECK_DISTANCE_H
#define CGAL_TOPOLOGICAL_SIGNATURES_3_BOTTLENECK_DISTANCE_H

#include <CGAL/Topological_signatures_3/Persistence_diagram.h>
#include <CGAL/Topological_signatures_3/internal/Bottleneck_matcher.h>
#include <CGAL/Topological_signatures_3/internal/diagram_point_access.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <stdexcept>
#include <utility>
#include <vector>

namespace CGAL {
namespace Topological_signatures_3 {

/// \ingroup PkgTopologicalSignatures3Ref
/// The result of `bottleneck_matching()`: the bottleneck distance and an
/// optimal matching that achieves it.
struct Bottleneck_matching
{
  /// The index that stands for the diagonal in a pair.
  static constexpr std::size_t no_point = std::numeric_limits<std::size_t>::max();

  /// The bottleneck distance.
  double distance = 0;
  /// The matching, as pairs (index in the first diagram, index in the second),
  /// indices in the order of the input ranges: `(i, no_point)` matches point `i`
  /// of the first diagram to the diagonal, `(no_point, j)` point `j` of the
  /// second.  Every point appears in exactly one pair, and the largest cost of
  /// a pair is `distance`.  The pairs of essential points come first.  Empty
  /// when `distance` is infinite (different numbers of essential points).
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
};

namespace internal {

struct Split_diagram
{
  Finite_points finite;
  std::vector<std::size_t> finite_index;                 // local index -> input index
  std::vector<std::pair<double, std::size_t>> essential; // (birth, input index)
};

template <typename PointRange>
Split_diagram split_diagram(const PointRange& points)
{
  const double inf = std::numeric_limits<double>::infinity();
  Split_diagram s;
  std::size_t k = 0;
  for (const auto& p : points) {
    const double b = birth_of(p), d = death_of(p);
    if (std::isnan(b) || std::isnan(d))
      throw std::invalid_argument("bottleneck_distance: a diagram point has a NaN coordinate");
    if (d < b)
      throw std::invalid_argument("bottleneck_distance: a diagram point lies below the diagonal (death < birth)");
    if (!std::isfinite(b))
      throw std::invalid_argument("bottleneck_distance: a diagram point has an infinite birth");
    if (d == inf) {
      s.essential.emplace_back(b, k);
    } else {
      s.finite.push_back(b, d);
      s.finite_index.push_back(k);
    }
    ++k;
  }
  return s;
}

template <typename PointRange1, typename PointRange2>
double bottleneck(const PointRange1& first, const PointRange2& second,
                  std::vector<std::pair<std::size_t, std::size_t>>* pairs)
{
  Split_diagram a = split_diagram(first);
  Split_diagram b = split_diagram(second);
  if (pairs) pairs->clear();
  if (a.essential.size() != b.essential.size()) return std::numeric_limits<double>::infinity();

  // Essential points lie on the line at infinity: matching them by sorted
  // births is optimal for the largest difference of births.
  std::sort(a.essential.begin(), a.essential.end());
  std::sort(b.essential.begin(), b.essential.end());
  double essential_cost = 0;
  for (std::size_t k = 0; k < a.essential.size(); ++k) {
    essential_cost = (std::max)(essential_cost, std::abs(a.essential[k].first - b.essential[k].first));
    if (pairs) pairs->emplace_back(a.essential[k].second, b.essential[k].second);
  }

  std::vector<std::pair<int, int>> finite_pairs;
  const double finite_cost = finite_bottleneck(a.finite, b.finite, pairs ? &finite_pairs : nullptr);
  if (pairs)
    for (const auto& p : finite_pairs)
      pairs->emplace_back(p.first < 0 ? Bottleneck_matching::no_point : a.finite_index[std::size_t(p.first)],
                          p.second < 0 ? Bottleneck_matching::no_point : b.finite_index[std::size_t(p.second)]);
  return (std::max)(essential_cost, finite_cost);
}

} // namespace internal

/// \ingroup PkgTopologicalSignatures3Ref
/// Computes the bottleneck distance between two persistence diagrams, exactly
/// (SPEC section 6): the least `e` such that the finite points can be matched
/// with l-infinity cost at most `e`, a point of either diagram being allowed to
/// go to its projection on the diagonal at cost `(death - birth) / 2`, and the
/// essential points (death `+infinity`) being matched among themselves by
/// sorted births at cost `|birth1 - birth2|`.  The result is one of these cost
/// values, computed by exactly these formulas, never an approximation.
///
/// \tparam PointRange1, PointRange2 ranges whose value type is a model of
///         `PersistenceDiagramPoint`: `Persistence_point` or `std::pair<T, T>`
///         (birth, death); the two may differ.
///
/// \returns `+infinity` when the diagrams have different numbers of essential
///          points, 0 when both are empty.
/// \throws std::invalid_argument for a point with a NaN coordinate, an
///         infinite birth, or a death smaller than its birth.
///
/// Complexity: `O(n)` memory for `n` points.  A binary search over the
/// candidate values, drawn at random from kd-tree queries instead of all `n^2`
/// being listed, makes `O(log n)` perfect-matching tests; each is a
/// Hopcroft-Karp (`O(sqrt n)` phases) whose edges are found by l-infinity range
/// queries in a kd-tree, and starts from the matching of an earlier test.
/// `examples/benchmark/bottleneck_benchmark.cpp` times it.
template <typename PointRange1, typename PointRange2>
double bottleneck_distance(const PointRange1& a, const PointRange2& b)
{
  return internal::bottleneck(a, b, nullptr);
}

/// \ingroup PkgTopologicalSignatures3Ref
/// Same as `bottleneck_distance(a, b)`, and writes an optimal matching to
/// `matching` as `std::pair<std::size_t, std::size_t>` values, with the
/// convention of `Bottleneck_matching::pairs`.
template <typename PointRange1, typename PointRange2, typename OutputIterator>
double bottleneck_distance(const PointRange1& a, const PointRange2& b, OutputIterator matching)
{
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  const double d = internal::bottleneck(a, b, &pairs);
  std::copy(pairs.begin(), pairs.end(), matching);
  return d;
}

/// \ingroup PkgTopologicalSignatures3Ref
/// The bottleneck distance of `bottleneck_distance(a, b)` together with an
/// optimal matching.
template <typename PointRange1, typename PointRange2>
Bottleneck_matching bottleneck_matching(const PointRange1& a, const PointRange2& b)
{
  Bottleneck_matching result;
  result.distance = internal::bottleneck(a, b, &result.pairs);
  return result;
}

} // namespace Topological_signatures_3
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIGNATURES_3_BOTTLENECK_DISTANCE_H
