// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_TOPOLOGICAL_SIGNATURES_3_SEGMENTATION_KNN_FACE_LABELING_H
#define CGAL_TOPOLOGICAL_SIGNATURES_3_SEGMENTATION_KNN_FACE_LABELING_H

/// \file knn_face_labeling.h
/// The paper's nearest-neighbour labeling (its Figure 8): each query takes the
/// most common label among its `k` nearest training points in signature space.

#include <CGAL/Topological_signatures_3/internal/Kd_tree.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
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
/// over a fixed point set (row-major, `d` values per point), on the package's
/// kd-tree searched branch and bound.
class Knn_index
{
  internal::Kd_tree<> m_tree;
  Knn_metric m_metric;

public:
  Knn_index(const std::vector<double>& points, std::size_t dimension, Knn_metric metric = Knn_metric::euclidean)
      : m_metric(metric)
  {
    if (dimension == 0 || points.size() % dimension != 0)
      throw std::invalid_argument("Knn_index: the point array is not a whole number of points");
    m_tree.build(points.size() / dimension, dimension, 64,
                 [&](std::size_t i, std::size_t a) { return points[i * dimension + a]; });
  }

  std::size_t size() const { return m_tree.size(); }
  Knn_metric metric() const { return m_metric; }

  /// The ids of the `k` nearest points to `query` (`d` values), nearest first;
  /// equal distances in the order of the ids.
  std::vector<std::size_t> nearest(const double* query, std::size_t k) const
  {
    std::vector<std::size_t> ids;
    if (m_metric == Knn_metric::chebyshev)
      m_tree.nearest<internal::Chebyshev_metric>(query, k, ids);
    else
      m_tree.nearest<internal::Squared_euclidean_metric>(query, k, ids);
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
