// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_TOPOLOGICAL_SIGNATURES_3_SEGMENTATION_KNN_FACE_LABELING_H
#define CGAL_TOPOLOGICAL_SIGNATURES_3_SEGMENTATION_KNN_FACE_LABELING_H

/// \file knn_face_labeling.h
/// The paper's nearest-neighbour labeling (its Figure 8): each query takes the
/// most common label among its `k` nearest training points in signature space.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numeric>
#include <queue>
#include <stdexcept>
#include <utility>
#include <vector>

namespace CGAL {
namespace Topological_signatures_3 {

/// \ingroup PkgTopologicalSignatures3Segmentation
/// The metric of a `Knn_index`.
enum class Knn_metric
{
  euclidean, ///< `sqrt(sum_i (x_i - y_i)^2)`
  chebyshev  ///< `max_i |x_i - y_i|`, the infinity norm the paper uses for its kNN labeling (Section 4)
};

/// \ingroup PkgTopologicalSignatures3Segmentation
/// An exact k-nearest-neighbour search in `R^d` (Euclidean or Chebyshev metric)
/// over a fixed point set (row-major, `d` values per point): a kd-tree split at
/// the median of the widest coordinate, searched branch and bound.  Both
/// metrics prune alike: a point beyond a splitting plane is at least the
/// distance to that plane away.
class Knn_index
{
  std::vector<double> m_points;
  std::size_t m_dimension;
  Knn_metric m_metric;
  std::vector<std::size_t> m_order; // point ids, arranged as the tree's leaves
  struct Node
  {
    std::size_t begin, end; // range of m_order
    std::size_t axis;
    double split;
    std::size_t left = 0, right = 0; // children (0: a leaf)
  };
  std::vector<Node> m_nodes;

  double coordinate(std::size_t p, std::size_t axis) const { return m_points[p * m_dimension + axis]; }

  std::size_t build(std::size_t begin, std::size_t end)
  {
    const std::size_t id = m_nodes.size();
    m_nodes.push_back(Node{begin, end, 0, 0.});
    if (end - begin <= 16) return id;
    std::size_t axis = 0;
    double widest = -1;
    for (std::size_t a = 0; a < m_dimension; ++a) {
      double low = coordinate(m_order[begin], a), high = low;
      for (std::size_t i = begin; i < end; ++i) {
        low = (std::min)(low, coordinate(m_order[i], a));
        high = (std::max)(high, coordinate(m_order[i], a));
      }
      if (high - low > widest) {
        widest = high - low;
        axis = a;
      }
    }
    if (!(widest > 0)) return id; // all points equal: a leaf
    const std::size_t middle = begin + (end - begin) / 2;
    std::nth_element(m_order.begin() + begin, m_order.begin() + middle, m_order.begin() + end,
                     [&](std::size_t p, std::size_t q) { return coordinate(p, axis) < coordinate(q, axis); });
    m_nodes[id].axis = axis;
    m_nodes[id].split = coordinate(m_order[middle], axis);
    const std::size_t left = build(begin, middle);
    const std::size_t right = build(middle, end);
    m_nodes[id].left = left;
    m_nodes[id].right = right;
    return id;
  }

  // (distance, point id), a max-heap; the Euclidean distance is kept squared.
  typedef std::pair<double, std::size_t> Candidate;

  double distance(std::size_t p, const double* q) const
  {
    const double* x = &m_points[p * m_dimension];
    double d = 0;
    if (m_metric == Knn_metric::chebyshev)
      for (std::size_t a = 0; a < m_dimension; ++a) d = (std::max)(d, std::abs(x[a] - q[a]));
    else
      for (std::size_t a = 0; a < m_dimension; ++a) d += (x[a] - q[a]) * (x[a] - q[a]);
    return d;
  }

  void search(std::size_t node, const double* q, std::size_t k, std::priority_queue<Candidate>& best) const
  {
    const Node& n = m_nodes[node];
    if (n.left == 0) {
      for (std::size_t i = n.begin; i < n.end; ++i) {
        const std::size_t p = m_order[i];
        const double d = distance(p, q);
        // Ties go to the smaller point id, so that the answer is deterministic.
        if (best.size() < k)
          best.emplace(d, p);
        else if (Candidate(d, p) < best.top()) {
          best.pop();
          best.emplace(d, p);
        }
      }
      return;
    }
    const double delta = q[n.axis] - n.split;
    const std::size_t near = delta < 0 ? n.left : n.right, far = delta < 0 ? n.right : n.left;
    search(near, q, k, best);
    const double plane = m_metric == Knn_metric::chebyshev ? std::abs(delta) : delta * delta;
    if (best.size() < k || plane <= best.top().first) search(far, q, k, best);
  }

public:
  Knn_index(std::vector<double> points, std::size_t dimension, Knn_metric metric = Knn_metric::euclidean)
      : m_points(std::move(points)), m_dimension(dimension), m_metric(metric)
  {
    if (dimension == 0 || m_points.size() % dimension != 0)
      throw std::invalid_argument("Knn_index: the point array is not a whole number of points");
    m_order.resize(m_points.size() / dimension);
    std::iota(m_order.begin(), m_order.end(), std::size_t(0));
    if (!m_order.empty()) build(0, m_order.size());
  }

  std::size_t size() const { return m_order.size(); }
  Knn_metric metric() const { return m_metric; }

  /// The ids of the `k` nearest points to `query` (`d` values), nearest first;
  /// equal distances in the order of the ids.
  std::vector<std::size_t> nearest(const double* query, std::size_t k) const
  {
    std::priority_queue<Candidate> best;
    if (k > 0 && !m_order.empty()) search(0, query, k, best);
    std::vector<std::size_t> ids(best.size());
    for (std::size_t i = ids.size(); i-- > 0; best.pop()) ids[i] = best.top().second;
    return ids;
  }
};

/// \ingroup PkgTopologicalSignatures3Segmentation
/// For each query row (`d` values), the most common of the labels of its `k`
/// nearest rows of `index`; a tie goes to the label of the nearest of the tied
/// labels' points.  `labels[i]` is the label of point `i` of the index.
inline std::vector<std::size_t> knn_labels(const Knn_index& index, const std::vector<std::size_t>& labels,
                                           const std::vector<double>& queries, std::size_t dimension, std::size_t k)
{
  if (labels.size() != index.size()) throw std::invalid_argument("knn_labels: one label per indexed point needed");
  if (dimension == 0 || queries.size() % dimension != 0)
    throw std::invalid_argument("knn_labels: the query array is not a whole number of points");
  const std::size_t label_count = labels.empty() ? 0 : *std::max_element(labels.begin(), labels.end()) + 1;
  std::vector<std::size_t> result(queries.size() / dimension, 0);
  std::vector<std::size_t> votes(label_count);
  for (std::size_t q = 0; q < result.size(); ++q) {
    const std::vector<std::size_t> ids = index.nearest(&queries[q * dimension], k);
    std::fill(votes.begin(), votes.end(), 0);
    for (std::size_t id : ids) ++votes[labels[id]];
    std::size_t best_votes = 0;
    for (std::size_t id : ids) // nearest first: the first label reaching the maximum wins ties
      if (votes[labels[id]] > best_votes) {
        best_votes = votes[labels[id]];
        result[q] = labels[id];
      }
  }
  return result;
}

} // namespace Topological_signatures_3
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIGNATURES_3_SEGMENTATION_KNN_FACE_LABELING_H
