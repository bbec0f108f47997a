// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_TOPOLOGICAL_SIGNATURES_3_INTERNAL_KD_TREE_H
#define CGAL_TOPOLOGICAL_SIGNATURES_3_INTERNAL_KD_TREE_H

// The package's one spatial index: a static kd-tree of points of R^d.  It
// serves the k nearest neighbours of the labeling (any d, Euclidean or
// Chebyshev), the Euclidean balls of the classical face features (d = 3) and,
// through `Linf_kd_tree`, the layered l-infinity queries of the bottleneck
// distance (d = 2).  CGAL's `Kd_tree` was measured in its place
// (`examples/benchmark/spatial_index_benchmark.cpp`): it has no layered
// queries, and in CGAL 5.5 its k-neighbour search with the l-infinity
// `Weighted_Minkowski_distance` misses true neighbours.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numeric>
#include <queue>
#include <utility>
#include <vector>

namespace CGAL {
namespace Topological_signatures_3 {
namespace internal {

/// `sum_i (x_i - y_i)^2`, the Euclidean distance squared.
struct Squared_euclidean_metric
{
  static double add(double sum, double difference) { return sum + difference * difference; }
};

/// `max_i |x_i - y_i|`, the Chebyshev (l-infinity) distance.
struct Chebyshev_metric
{
  static double add(double sum, double difference) { return (std::max)(sum, std::abs(difference)); }
};

/// Every node keeps the bounding box of its points and, unless it is a leaf,
/// splits the widest side of that box (the first on ties) at the median; the
/// two children of a node are consecutive nodes.  The coordinates are stored
/// in the tree's order (a point's *slot*), so that leaves scan contiguous
/// memory.  `Dimension` is the dimension, or 0 for one given at run time.
template <int Dimension = 0>
class Kd_tree
{
public:
  static constexpr std::size_t no_child = (std::numeric_limits<std::size_t>::max)();

private:
  // A fixed dimension keeps the box in the node, beside what the queries read next.
  template <int D, typename Dummy = void>
  struct Box
  {
    double box[2 * D];
  };
  template <typename Dummy>
  struct Box<0, Dummy>
  {};

public:
  struct Node : Box<Dimension>
  {
    std::size_t begin = 0, end = 0; // the slots of its points
    std::size_t child = no_child;   // the children are `child` and `child + 1`
  };

  /// Indexes `count` points, `coordinate(i, a)` the `a`-th coordinate of point `i`.
  template <typename Coordinate>
  void build(std::size_t count, std::size_t dimension, std::size_t leaf_size, Coordinate coordinate)
  {
    m_dimension = Dimension > 0 ? std::size_t(Dimension) : dimension;
    m_leaf_size = (std::max<std::size_t>)(1, leaf_size);
    m_id.resize(count);
    std::iota(m_id.begin(), m_id.end(), std::size_t(0));
    m_nodes.clear();
    m_boxes.clear();
    m_points.clear();
    m_slot.assign(count, 0);
    if (count == 0) return;
    m_nodes.reserve(2 * (count / m_leaf_size + 1) + 1);
    m_nodes.push_back(Node());
    if (Dimension == 0) m_boxes.resize(2 * dim());
    build_node(0, 0, count, coordinate);
    m_points.resize(count * dim());
    for (std::size_t s = 0; s < count; ++s) {
      for (std::size_t a = 0; a < dim(); ++a) m_points[s * dim() + a] = coordinate(m_id[s], a);
      m_slot[m_id[s]] = s;
    }
  }

  std::size_t size() const { return m_id.size(); }
  std::size_t dim() const { return Dimension > 0 ? std::size_t(Dimension) : m_dimension; }
  bool empty() const { return m_nodes.empty(); }
  std::size_t node_count() const { return m_nodes.size(); }
  const Node& node(std::size_t n) const { return m_nodes[n]; }
  bool is_leaf(std::size_t n) const { return m_nodes[n].child == no_child; }

  /// The point of a slot, its index, and the slot of an index.
  const double* point(std::size_t slot) const { return &m_points[slot * dim()]; }
  std::size_t id(std::size_t slot) const { return m_id[slot]; }
  std::size_t slot(std::size_t id) const { return m_slot[id]; }

  /// The box of node `n` on `axis`.
  double low(std::size_t n, std::size_t axis) const { return box(n)[axis]; }
  double high(std::size_t n, std::size_t axis) const { return box(n)[dim() + axis]; }

  /// How far `x` is from the box of `n` along `axis` (0 inside it), and how
  /// far from its farther side: bounds of any of its points' differences.
  double gap(std::size_t n, std::size_t axis, double x) const
  {
    const double lo = low(n, axis), hi = high(n, axis);
    return x < lo ? lo - x : (x > hi ? x - hi : 0.);
  }
  double reach(std::size_t n, std::size_t axis, double x) const
  {
    return (std::max)(high(n, axis) - x, x - low(n, axis));
  }

  /// Lower and upper bounds, in `Metric`, of the distance from `q` to the
  /// points of `n`; computed by the subtractions of `distance()`, so that
  /// rounding never puts a point outside its node's bounds.
  template <typename Metric>
  double lower_bound(std::size_t n, const double* q) const
  {
    double d = 0;
    for (std::size_t a = 0; a < dim(); ++a) d = Metric::add(d, gap(n, a, q[a]));
    return d;
  }
  template <typename Metric>
  double upper_bound(std::size_t n, const double* q) const
  {
    double d = 0;
    for (std::size_t a = 0; a < dim(); ++a) d = Metric::add(d, reach(n, a, q[a]));
    return d;
  }
  template <typename Metric>
  double distance(std::size_t slot, const double* q) const
  {
    const double* x = point(slot);
    double d = 0;
    for (std::size_t a = 0; a < dim(); ++a) d = Metric::add(d, x[a] - q[a]);
    return d;
  }

  /// The indices of the `k` nearest points to `q`, nearest first; equal
  /// distances in the order of the indices.
  template <typename Metric>
  void nearest(const double* q, std::size_t k, std::vector<std::size_t>& ids) const
  {
    std::priority_queue<Candidate> best;
    if (k > 0 && !empty()) nearest<Metric>(0, q, k, best);
    ids.resize(best.size());
    for (std::size_t i = ids.size(); i-- > 0; best.pop()) ids[i] = best.top().second;
  }

  /// The indices of the points within Euclidean distance `radius` of `q`
  /// (closed ball), in the order of their slots: the same on every run.
  void ball(const double* q, double radius, std::vector<std::size_t>& ids) const
  {
    ids.clear();
    if (!empty()) ball(0, q, radius * radius, ids);
  }

private:
  // (distance, index), a max-heap: its top is the worst of the best so far.
  typedef std::pair<double, std::size_t> Candidate;

  const double* box(std::size_t n) const
  {
    if constexpr (Dimension > 0) return m_nodes[n].box;
    else return &m_boxes[2 * dim() * n];
  }
  double* box(std::size_t n) { return const_cast<double*>(static_cast<const Kd_tree&>(*this).box(n)); }

  template <typename Coordinate>
  void build_node(std::size_t n, std::size_t begin, std::size_t end, Coordinate& coordinate)
  {
    const std::size_t d = dim();
    double* box = this->box(n);
    for (std::size_t a = 0; a < d; ++a) box[a] = box[d + a] = coordinate(m_id[begin], a);
    for (std::size_t s = begin + 1; s < end; ++s)
      for (std::size_t a = 0; a < d; ++a) {
        const double x = coordinate(m_id[s], a);
        box[a] = (std::min)(box[a], x);
        box[d + a] = (std::max)(box[d + a], x);
      }
    m_nodes[n].begin = begin;
    m_nodes[n].end = end;
    if (end - begin <= m_leaf_size) return;
    std::size_t axis = 0;
    for (std::size_t a = 1; a < d; ++a)
      if (box[d + a] - box[a] > box[d + axis] - box[axis]) axis = a;
    const std::size_t middle = begin + (end - begin) / 2;
    std::nth_element(m_id.begin() + begin, m_id.begin() + middle, m_id.begin() + end,
                     [&](std::size_t p, std::size_t q) { return coordinate(p, axis) < coordinate(q, axis); });
    const std::size_t c = m_nodes.size();
    m_nodes[n].child = c;
    m_nodes.push_back(Node());
    m_nodes.push_back(Node());
    if (Dimension == 0) m_boxes.resize(m_boxes.size() + 4 * d);
    build_node(c, begin, middle, coordinate);
    build_node(c + 1, middle, end, coordinate);
  }

  template <typename Metric>
  void nearest(std::size_t n, const double* q, std::size_t k, std::priority_queue<Candidate>& best) const
  {
    const Node& nd = m_nodes[n];
    if (nd.child == no_child) {
      for (std::size_t s = nd.begin; s < nd.end; ++s) {
        const Candidate c(distance<Metric>(s, q), m_id[s]);
        if (best.size() < k)
          best.push(c);
        else if (c < best.top()) {
          best.pop();
          best.push(c);
        }
      }
      return;
    }
    // The closer child first: it shrinks the k-th distance sooner.
    std::size_t near = nd.child, far = nd.child + 1;
    double near_bound = lower_bound<Metric>(near, q), far_bound = lower_bound<Metric>(far, q);
    if (far_bound < near_bound) {
      std::swap(near, far);
      std::swap(near_bound, far_bound);
    }
    if (best.size() < k || near_bound <= best.top().first) nearest<Metric>(near, q, k, best);
    if (best.size() < k || far_bound <= best.top().first) nearest<Metric>(far, q, k, best);
  }

  void ball(std::size_t n, const double* q, double r2, std::vector<std::size_t>& ids) const
  {
    if (lower_bound<Squared_euclidean_metric>(n, q) > r2) return;
    const Node& nd = m_nodes[n];
    if (upper_bound<Squared_euclidean_metric>(n, q) <= r2) { // the whole box is inside
      ids.insert(ids.end(), m_id.begin() + nd.begin, m_id.begin() + nd.end);
      return;
    }
    if (nd.child == no_child) {
      for (std::size_t s = nd.begin; s < nd.end; ++s)
        if (distance<Squared_euclidean_metric>(s, q) <= r2) ids.push_back(m_id[s]);
      return;
    }
    ball(nd.child, q, r2, ids);
    ball(nd.child + 1, q, r2, ids);
  }

  std::size_t m_dimension = Dimension > 0 ? std::size_t(Dimension) : 0;
  std::size_t m_leaf_size = 8;
  std::vector<std::size_t> m_id;   // slot -> index of the point
  std::vector<std::size_t> m_slot; // index of the point -> slot
  std::vector<double> m_points;    // coordinates in slot order
  std::vector<Node> m_nodes;
  std::vector<double> m_boxes;     // per node, in a run-time dimension: d lower then d upper coordinates
};

} // namespace internal
} // namespace Topological_signatures_3
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIGNATURES_3_INTERNAL_KD_TREE_H
