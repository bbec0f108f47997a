// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_TOPOLOGICAL_SIGNATURES_3_INTERNAL_LINF_KD_TREE_H
#define CGAL_TOPOLOGICAL_SIGNATURES_3_INTERNAL_LINF_KD_TREE_H

#include <CGAL/Topological_signatures_3/internal/Kd_tree.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

namespace CGAL {
namespace Topological_signatures_3 {
namespace internal {

/// The l-infinity distance of two finite diagram points, computed in the one
/// way the whole package uses, so that a distance is a reproducible double.
inline double linf_distance(double b1, double d1, double b2, double d2)
{
  return (std::max)(std::abs(b1 - b2), std::abs(d1 - d2));
}

/// The layered l-infinity queries of the bottleneck distance over a
/// `Kd_tree<2>` of diagram points, each point carrying an integer key that can
/// change, every node keeping the largest key below it.  The matching uses
/// the keys as BFS layers: "find a point within `e` whose key is at least `k`,
/// and change its key" prunes the subtrees whose keys are all smaller, so
/// every query skips the points that a phase has already used.
///
/// Exactness: a node is pruned with the bounds of `Kd_tree`, computed by the
/// same floating-point subtractions as `linf_distance`; rounding is monotone,
/// so the bounds never contradict the distance of a point inside, and points
/// themselves are always tested with `linf_distance`.
class Linf_kd_tree
{
public:
  static constexpr std::size_t npos = std::numeric_limits<std::size_t>::max();

  Linf_kd_tree() = default;

  void build(const std::vector<double>& x, const std::vector<double>& y)
  {
    tree_.build(x.size(), 2, leaf_size, [&](std::size_t i, std::size_t a) { return a == 0 ? x[i] : y[i]; });
    key_.assign(x.size(), 0);
    max_key_.assign(tree_.node_count(), 0);
  }

  std::size_t size() const { return tree_.size(); }

  void reset_keys(int k)
  {
    std::fill(key_.begin(), key_.end(), k);
    std::fill(max_key_.begin(), max_key_.end(), k);
  }

  /// Sets to `k` every key that is at least `threshold`.
  void lower_keys(int threshold, int k)
  {
    for (int& key : key_)
      if (key >= threshold) key = k;
    // Children come after their parent: refresh from the last node back.
    for (std::size_t n = tree_.node_count(); n-- > 0;) {
      if (tree_.is_leaf(n)) refresh_leaf(n);
      else refresh_inner(n);
    }
  }

  int key(std::size_t i) const { return key_[tree_.slot(i)]; }

  void set_key(std::size_t i, int k)
  {
    const std::size_t s = tree_.slot(i);
    // Walk down to the leaf of slot `s`, then fix the maxima on the way up.
    std::size_t path[128];
    std::size_t depth = 0;
    std::size_t n = 0;
    while (!tree_.is_leaf(n)) {
      path[depth++] = n;
      const std::size_t c = tree_.node(n).child;
      n = s < tree_.node(c).end ? c : c + 1;
    }
    key_[s] = k;
    refresh_leaf(n);
    while (depth > 0) refresh_inner(path[--depth]);
  }

  /// Some point within distance `e` of `(x, y)` whose key is at least
  /// `min_key`, its key set to `new_key`; `npos` if there is none.
  std::size_t take_one(double x, double y, double e, int min_key, int new_key)
  {
    if (tree_.empty()) return npos;
    const double q[2] = {x, y};
    return take_one(0, q, e, min_key, new_key);
  }

  /// Calls `f(i)` for every point within `e` of `(x, y)` whose key is at least
  /// `min_key`, after setting its key to `new_key` (which must be smaller).
  template <typename F>
  void take_all(double x, double y, double e, int min_key, int new_key, F&& f)
  {
    const double q[2] = {x, y};
    if (!tree_.empty()) take_all(0, q, e, min_key, new_key, f);
  }

  /// The distance from `(x, y)` to the closest point, `+infinity` if empty.
  double nearest_distance(double x, double y) const
  {
    double best = std::numeric_limits<double>::infinity();
    const double q[2] = {x, y};
    if (!tree_.empty()) nearest(0, q, best);
    return best;
  }

  /// The number of points `p` with `lo < linf_distance((x, y), p) < hi`.
  std::size_t count_between(double x, double y, double lo, double hi) const
  {
    const double q[2] = {x, y};
    return tree_.empty() ? 0 : count_between(0, q, lo, hi);
  }

  /// Calls `f(distance)` for every point at distance strictly between `lo` and `hi`,
  /// always in the same order.
  template <typename F>
  void for_each_between(double x, double y, double lo, double hi, F&& f) const
  {
    const double q[2] = {x, y};
    if (!tree_.empty()) for_each_between(0, q, lo, hi, f);
  }

private:
  static constexpr std::size_t leaf_size = 8;
  typedef Kd_tree<2> Tree;

  double lower_bound(std::size_t n, const double* q) const { return tree_.lower_bound<Chebyshev_metric>(n, q); }
  double upper_bound(std::size_t n, const double* q) const { return tree_.upper_bound<Chebyshev_metric>(n, q); }
  double distance(std::size_t s, const double* q) const
  {
    const double* p = tree_.point(s);
    return linf_distance(q[0], q[1], p[0], p[1]);
  }

  void refresh_leaf(std::size_t n)
  {
    const Tree::Node& nd = tree_.node(n);
    int m = key_[nd.begin];
    for (std::size_t s = nd.begin + 1; s < nd.end; ++s) m = (std::max)(m, key_[s]);
    max_key_[n] = m;
  }
  void refresh_inner(std::size_t n)
  {
    const std::size_t c = tree_.node(n).child;
    max_key_[n] = (std::max)(max_key_[c], max_key_[c + 1]);
  }

  std::size_t take_one(std::size_t n, const double* q, double e, int min_key, int new_key)
  {
    if (max_key_[n] < min_key || lower_bound(n, q) > e) return npos;
    const Tree::Node& nd = tree_.node(n);
    if (tree_.is_leaf(n)) {
      for (std::size_t s = nd.begin; s < nd.end; ++s)
        if (key_[s] >= min_key && distance(s, q) <= e) {
          key_[s] = new_key;
          refresh_leaf(n);
          return tree_.id(s);
        }
      return npos;
    }
    const std::size_t c = nd.child;
    std::size_t found = take_one(c, q, e, min_key, new_key);
    if (found == npos) found = take_one(c + 1, q, e, min_key, new_key);
    if (found != npos) refresh_inner(n);
    return found;
  }

  template <typename F>
  void take_all(std::size_t n, const double* q, double e, int min_key, int new_key, F& f)
  {
    if (max_key_[n] < min_key || lower_bound(n, q) > e) return;
    const Tree::Node& nd = tree_.node(n);
    if (tree_.is_leaf(n)) {
      bool changed = false;
      for (std::size_t s = nd.begin; s < nd.end; ++s)
        if (key_[s] >= min_key && distance(s, q) <= e) {
          key_[s] = new_key;
          changed = true;
          f(tree_.id(s));
        }
      if (changed) refresh_leaf(n);
      return;
    }
    const std::size_t c = nd.child;
    take_all(c, q, e, min_key, new_key, f);
    take_all(c + 1, q, e, min_key, new_key, f);
    refresh_inner(n);
  }

  void nearest(std::size_t n, const double* q, double& best) const
  {
    if (lower_bound(n, q) >= best) return;
    const Tree::Node& nd = tree_.node(n);
    if (tree_.is_leaf(n)) {
      for (std::size_t s = nd.begin; s < nd.end; ++s) best = (std::min)(best, distance(s, q));
      return;
    }
    const std::size_t c = nd.child;
    // The closer child first: it shrinks `best` sooner.
    if (lower_bound(c, q) <= lower_bound(c + 1, q)) {
      nearest(c, q, best);
      nearest(c + 1, q, best);
    } else {
      nearest(c + 1, q, best);
      nearest(c, q, best);
    }
  }

  std::size_t count_between(std::size_t n, const double* q, double lo, double hi) const
  {
    const double lb = lower_bound(n, q), ub = upper_bound(n, q);
    if (lb >= hi || ub <= lo) return 0;
    const Tree::Node& nd = tree_.node(n);
    if (lb > lo && ub < hi) return nd.end - nd.begin;
    if (tree_.is_leaf(n)) {
      std::size_t k = 0;
      for (std::size_t s = nd.begin; s < nd.end; ++s) {
        const double d = distance(s, q);
        if (lo < d && d < hi) ++k;
      }
      return k;
    }
    return count_between(nd.child, q, lo, hi) + count_between(nd.child + 1, q, lo, hi);
  }

  template <typename F>
  void for_each_between(std::size_t n, const double* q, double lo, double hi, F& f) const
  {
    if (lower_bound(n, q) >= hi || upper_bound(n, q) <= lo) return;
    const Tree::Node& nd = tree_.node(n);
    if (tree_.is_leaf(n)) {
      for (std::size_t s = nd.begin; s < nd.end; ++s) {
        const double d = distance(s, q);
        if (lo < d && d < hi) f(d);
      }
      return;
    }
    for_each_between(nd.child, q, lo, hi, f);
    for_each_between(nd.child + 1, q, lo, hi, f);
  }

  Tree tree_;
  std::vector<int> key_;     // key of every slot
  std::vector<int> max_key_; // largest key of every node
};

} // namespace internal
} // namespace Topological_signatures_3
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIGNATURES_3_INTERNAL_LINF_KD_TREE_H
