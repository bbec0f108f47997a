// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_TOPOLOGICAL_SIGNATURES_3_INTERNAL_LINF_KD_TREE_H
#define CGAL_TOPOLOGICAL_SIGNATURES_3_INTERNAL_LINF_KD_TREE_H

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numeric>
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

/// A static 2D kd-tree of points for l-infinity queries, each point carrying an
/// integer key that can change, every node keeping the largest key below it.
/// The matching of the bottleneck distance uses the keys as BFS layers: "find
/// a point within `e` whose key is at least `k`, and change its key" prunes the
/// subtrees whose keys are all smaller, so every query skips the points that a
/// phase has already used.
///
/// Exactness: a node is pruned with bounds computed from its bounding box by
/// the same floating-point subtractions as `linf_distance`; rounding is
/// monotone, so the bounds never contradict the distance of a point inside, and
/// points themselves are always tested with `linf_distance`.
class Linf_kd_tree
{
public:
  static constexpr std::size_t npos = std::numeric_limits<std::size_t>::max();

  Linf_kd_tree() = default;

  void build(const std::vector<double>& x, const std::vector<double>& y)
  {
    const std::size_t n = x.size();
    id_.resize(n);
    std::iota(id_.begin(), id_.end(), std::size_t(0));
    px_ = x;
    py_ = y;
    nodes_.clear();
    if (n == 0) {
      key_.clear();
      slot_.clear();
      return;
    }
    nodes_.reserve(2 * (n / leaf_size + 1) + 1);
    nodes_.push_back(Node());
    build_node(0, 0, n);
    // Store the coordinates in tree order: the leaves scan contiguous memory.
    std::vector<double> sx(n), sy(n);
    slot_.resize(n);
    for (std::size_t s = 0; s < n; ++s) {
      sx[s] = x[id_[s]];
      sy[s] = y[id_[s]];
      slot_[id_[s]] = s;
    }
    px_.swap(sx);
    py_.swap(sy);
    key_.assign(n, 0);
  }

  std::size_t size() const { return id_.size(); }

  void reset_keys(int k)
  {
    std::fill(key_.begin(), key_.end(), k);
    for (Node& nd : nodes_) nd.max_key = k;
  }

  /// Sets to `k` every key that is at least `threshold`.
  void lower_keys(int threshold, int k)
  {
    for (int& key : key_)
      if (key >= threshold) key = k;
    // Children come after their parent: refresh from the last node back.
    for (std::size_t n = nodes_.size(); n-- > 0;) {
      if (nodes_[n].child == no_child) refresh_leaf(n);
      else refresh_inner(n);
    }
  }

  int key(std::size_t i) const { return key_[slot_[i]]; }

  void set_key(std::size_t i, int k)
  {
    const std::size_t s = slot_[i];
    // Walk down to the leaf of slot `s`, then fix the maxima on the way up.
    std::size_t path[128];
    std::size_t depth = 0;
    std::size_t n = 0;
    while (nodes_[n].child != no_child) {
      path[depth++] = n;
      const std::size_t c = nodes_[n].child;
      n = s < nodes_[c].end ? c : c + 1;
    }
    key_[s] = k;
    refresh_leaf(n);
    while (depth > 0) refresh_inner(path[--depth]);
  }

  /// Some point within distance `e` of `(x, y)` whose key is at least
  /// `min_key`, its key set to `new_key`; `npos` if there is none.
  std::size_t take_one(double x, double y, double e, int min_key, int new_key)
  {
    if (nodes_.empty()) return npos;
    return take_one(0, x, y, e, min_key, new_key);
  }

  /// Calls `f(i)` for every point within `e` of `(x, y)` whose key is at least
  /// `min_key`, after setting its key to `new_key` (which must be smaller).
  template <typename F>
  void take_all(double x, double y, double e, int min_key, int new_key, F&& f)
  {
    if (!nodes_.empty()) take_all(0, x, y, e, min_key, new_key, f);
  }

  /// The distance from `(x, y)` to the closest point, `+infinity` if empty.
  double nearest_distance(double x, double y) const
  {
    double best = std::numeric_limits<double>::infinity();
    if (!nodes_.empty()) nearest(0, x, y, best);
    return best;
  }

  /// The number of points `p` with `lo < linf_distance((x, y), p) < hi`.
  std::size_t count_between(double x, double y, double lo, double hi) const
  {
    return nodes_.empty() ? 0 : count_between(0, x, y, lo, hi);
  }

  /// Calls `f(distance)` for every point at distance strictly between `lo` and `hi`,
  /// always in the same order.
  template <typename F>
  void for_each_between(double x, double y, double lo, double hi, F&& f) const
  {
    if (!nodes_.empty()) for_each_between(0, x, y, lo, hi, f);
  }

private:
  static constexpr std::size_t leaf_size = 8;
  static constexpr std::size_t no_child = std::numeric_limits<std::size_t>::max();

  struct Node
  {
    double xmin = 0, xmax = 0, ymin = 0, ymax = 0;
    std::size_t begin = 0, end = 0;
    std::size_t child = no_child; // the two children are `child` and `child + 1`
    int max_key = 0;
  };

  void build_node(std::size_t n, std::size_t begin, std::size_t end)
  {
    double xmin = px_[id_[begin]], xmax = xmin, ymin = py_[id_[begin]], ymax = ymin;
    for (std::size_t s = begin + 1; s < end; ++s) {
      const double x = px_[id_[s]], y = py_[id_[s]];
      xmin = (std::min)(xmin, x);
      xmax = (std::max)(xmax, x);
      ymin = (std::min)(ymin, y);
      ymax = (std::max)(ymax, y);
    }
    nodes_[n].xmin = xmin;
    nodes_[n].xmax = xmax;
    nodes_[n].ymin = ymin;
    nodes_[n].ymax = ymax;
    nodes_[n].begin = begin;
    nodes_[n].end = end;
    if (end - begin <= leaf_size) return;
    // Split the longer side of the box at the median.
    const bool by_x = xmax - xmin >= ymax - ymin;
    const std::size_t mid = begin + (end - begin) / 2;
    std::nth_element(id_.begin() + begin, id_.begin() + mid, id_.begin() + end,
                     [&](std::size_t a, std::size_t b) { return by_x ? px_[a] < px_[b] : py_[a] < py_[b]; });
    const std::size_t c = nodes_.size();
    nodes_[n].child = c;
    nodes_.push_back(Node());
    nodes_.push_back(Node());
    build_node(c, begin, mid);
    build_node(c + 1, mid, end);
  }

  // Lower and upper bounds of the distance from (x, y) to the points of a node.
  static double lower_bound(const Node& nd, double x, double y)
  {
    const double gx = x < nd.xmin ? nd.xmin - x : (x > nd.xmax ? x - nd.xmax : 0.);
    const double gy = y < nd.ymin ? nd.ymin - y : (y > nd.ymax ? y - nd.ymax : 0.);
    return (std::max)(gx, gy);
  }
  static double upper_bound(const Node& nd, double x, double y)
  {
    const double fx = (std::max)(nd.xmax - x, x - nd.xmin);
    const double fy = (std::max)(nd.ymax - y, y - nd.ymin);
    return (std::max)(fx, fy);
  }

  void refresh_leaf(std::size_t n)
  {
    Node& nd = nodes_[n];
    int m = key_[nd.begin];
    for (std::size_t s = nd.begin + 1; s < nd.end; ++s) m = (std::max)(m, key_[s]);
    nd.max_key = m;
  }
  void refresh_inner(std::size_t n)
  {
    const std::size_t c = nodes_[n].child;
    nodes_[n].max_key = (std::max)(nodes_[c].max_key, nodes_[c + 1].max_key);
  }

  std::size_t take_one(std::size_t n, double x, double y, double e, int min_key, int new_key)
  {
    const Node& nd = nodes_[n];
    if (nd.max_key < min_key || lower_bound(nd, x, y) > e) return npos;
    if (nd.child == no_child) {
      for (std::size_t s = nd.begin; s < nd.end; ++s)
        if (key_[s] >= min_key && linf_distance(x, y, px_[s], py_[s]) <= e) {
          key_[s] = new_key;
          refresh_leaf(n);
          return id_[s];
        }
      return npos;
    }
    const std::size_t c = nd.child;
    std::size_t found = take_one(c, x, y, e, min_key, new_key);
    if (found == npos) found = take_one(c + 1, x, y, e, min_key, new_key);
    if (found != npos) refresh_inner(n);
    return found;
  }

  template <typename F>
  void take_all(std::size_t n, double x, double y, double e, int min_key, int new_key, F& f)
  {
    const Node& nd = nodes_[n];
    if (nd.max_key < min_key || lower_bound(nd, x, y) > e) return;
    if (nd.child == no_child) {
      bool changed = false;
      for (std::size_t s = nd.begin; s < nd.end; ++s)
        if (key_[s] >= min_key && linf_distance(x, y, px_[s], py_[s]) <= e) {
          key_[s] = new_key;
          changed = true;
          f(id_[s]);
        }
      if (changed) refresh_leaf(n);
      return;
    }
    const std::size_t c = nd.child;
    take_all(c, x, y, e, min_key, new_key, f);
    take_all(c + 1, x, y, e, min_key, new_key, f);
    refresh_inner(n);
  }

  void nearest(std::size_t n, double x, double y, double& best) const
  {
    const Node& nd = nodes_[n];
    if (lower_bound(nd, x, y) >= best) return;
    if (nd.child == no_child) {
      for (std::size_t s = nd.begin; s < nd.end; ++s)
        best = (std::min)(best, linf_distance(x, y, px_[s], py_[s]));
      return;
    }
    const std::size_t c = nd.child;
    // The closer child first: it shrinks `best` sooner.
    if (lower_bound(nodes_[c], x, y) <= lower_bound(nodes_[c + 1], x, y)) {
      nearest(c, x, y, best);
      nearest(c + 1, x, y, best);
    } else {
      nearest(c + 1, x, y, best);
      nearest(c, x, y, best);
    }
  }

  std::size_t count_between(std::size_t n, double x, double y, double lo, double hi) const
  {
    const Node& nd = nodes_[n];
    const double lb = lower_bound(nd, x, y), ub = upper_bound(nd, x, y);
    if (lb >= hi || ub <= lo) return 0;
    if (lb > lo && ub < hi) return nd.end - nd.begin;
    if (nd.child == no_child) {
      std::size_t k = 0;
      for (std::size_t s = nd.begin; s < nd.end; ++s) {
        const double d = linf_distance(x, y, px_[s], py_[s]);
        if (lo < d && d < hi) ++k;
      }
      return k;
    }
    return count_between(nd.child, x, y, lo, hi) + count_between(nd.child + 1, x, y, lo, hi);
  }

  template <typename F>
  void for_each_between(std::size_t n, double x, double y, double lo, double hi, F& f) const
  {
    const Node& nd = nodes_[n];
    if (lower_bound(nd, x, y) >= hi || upper_bound(nd, x, y) <= lo) return;
    if (nd.child == no_child) {
      for (std::size_t s = nd.begin; s < nd.end; ++s) {
        const double d = linf_distance(x, y, px_[s], py_[s]);
        if (lo < d && d < hi) f(d);
      }
      return;
    }
    for_each_between(nd.child, x, y, lo, hi, f);
    for_each_between(nd.child + 1, x, y, lo, hi, f);
  }

  std::vector<double> px_, py_;  // coordinates, in tree order after build
  std::vector<std::size_t> id_;  // slot -> index of the point
  std::vector<std::size_t> slot_; // index of the point -> slot
  std::vector<int> key_;         // key of every slot
  std::vector<Node> nodes_;
};

} // namespace internal
} // namespace Topological_signatures_3
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIGNATURES_3_INTERNAL_LINF_KD_TREE_H
