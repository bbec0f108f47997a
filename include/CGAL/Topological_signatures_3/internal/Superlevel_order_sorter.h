// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_TOPOLOGICAL_SIGNATURES_3_INTERNAL_SUPERLEVEL_ORDER_SORTER_H
#define CGAL_TOPOLOGICAL_SIGNATURES_3_INTERNAL_SUPERLEVEL_ORDER_SORTER_H

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <utility>
#include <stdexcept>
#include <vector>

namespace CGAL {
namespace Topological_signatures_3 {
namespace internal {

/// Sorts the vertices of finite value into the filtration order of SPEC
/// section 2 (decreasing value, ties by increasing index) in linear expected
/// time: a counting sort into as many buckets as vertices, by a bucket number
/// that does not increase with the value, then each bucket sorted alone.  Why:
/// a comparison sort per base vertex would cost about as much as its shortest
/// paths.  Any values give the exact order: a crowded bucket is sorted with
/// `std::sort`, a small one by insertion.  Work arrays are kept between calls.
class Superlevel_order_sorter
{
public:
  typedef std::uint32_t Index;

  /// The order of the vertices `i < n` with `values[i]` finite.
  const std::vector<Index>& operator()(const double* values, std::size_t n)
  {
    if (n >= std::numeric_limits<Index>::max())
      throw std::invalid_argument("too many vertices for the persistence sweep (at most 2^32 - 2)");
    double lowest = std::numeric_limits<double>::infinity(), highest = -lowest;
    std::size_t m = 0;
    for (std::size_t i = 0; i < n; ++i)
      if (std::isfinite(values[i])) {
        lowest = std::min(lowest, values[i]);
        highest = std::max(highest, values[i]);
        ++m;
      }
    m_order.resize(m);
    m_sorted.resize(m);
    if (m == 0) return m_order;
    // About two buckets per vertex: few share one, so the final insertion pass
    // rarely moves anything.  (At most as many as a bucket number can name.)
    const std::size_t buckets = std::min<std::size_t>(2 * m, std::numeric_limits<Index>::max());
    double scale = (static_cast<double>(buckets) - 1) / (highest - lowest);
    if (!(scale < std::numeric_limits<double>::infinity())) scale = 0; // one value, or a range that overflows
    // highest - x does not decrease as x does, nor does its product with
    // scale >= 0: larger values never land in later buckets.
    const auto bucket = [highest, scale, buckets](double x) {
      return static_cast<Index>(std::min((highest - x) * scale, static_cast<double>(buckets - 1)));
    };
    m_start.assign(buckets + 1, 0);
    for (std::size_t i = 0; i < n; ++i)
      if (std::isfinite(values[i])) ++m_start[bucket(values[i]) + 1];
    Index crowded = 0;
    for (std::size_t b = 0; b < buckets; ++b) {
      crowded = std::max(crowded, m_start[b + 1]);
      m_start[b + 1] += m_start[b];
    }
    // By increasing index, so that ties come out sorted; each value beside its
    // vertex, so that the sorts below and the sweep read them in sequence.
    // m_start[b] moves from the start of bucket b to that of b + 1.
    for (std::size_t i = 0; i < n; ++i)
      if (std::isfinite(values[i])) {
        const Index place = m_start[bucket(values[i])]++;
        m_order[place] = static_cast<Index>(i);
        m_sorted[place] = values[i];
      }
    Index* order = m_order.data();
    double* sorted = m_sorted.data();
    if (crowded <= 32) { // one insertion pass: entries move within their bucket only
      insertion_sort(order, sorted, 0, m);
    } else { // a crowded bucket (values far from uniform): each bucket alone
      for (std::size_t b = 0; b < buckets; ++b) {
        const std::size_t first = b == 0 ? 0 : m_start[b - 1], last = m_start[b];
        if (last - first <= 32) {
          insertion_sort(order, sorted, first, last);
          continue;
        }
        std::vector<std::pair<double, Index> > entries(last - first);
        for (std::size_t i = first; i < last; ++i) entries[i - first] = std::make_pair(-sorted[i], order[i]);
        std::sort(entries.begin(), entries.end());
        for (std::size_t i = first; i < last; ++i) {
          sorted[i] = -entries[i - first].first;
          order[i] = entries[i - first].second;
        }
      }
    }
    return m_order;
  }

  /// The values of the last order, in that order.
  const std::vector<double>& sorted_values() const { return m_sorted; }

private:
  std::vector<Index> m_order, m_start;
  std::vector<double> m_sorted;

  static void insertion_sort(Index* order, double* sorted, std::size_t first, std::size_t last)
  {
    for (std::size_t i = first + 1; i < last; ++i) {
      const Index x = order[i];
      const double value = sorted[i];
      std::size_t j = i;
      for (; j > first && (value > sorted[j - 1] || (value == sorted[j - 1] && x < order[j - 1])); --j) {
        order[j] = order[j - 1];
        sorted[j] = sorted[j - 1];
      }
      order[j] = x;
      sorted[j] = value;
    }
  }
};
} // namespace internal
} // namespace Topological_signatures_3
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIGNATURES_3_INTERNAL_SUPERLEVEL_ORDER_SORTER_H
