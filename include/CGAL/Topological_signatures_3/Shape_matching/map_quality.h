// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_TOPOLOGICAL_SIGNATURES_3_SHAPE_MATCHING_MAP_QUALITY_H
#define CGAL_TOPOLOGICAL_SIGNATURES_3_SHAPE_MATCHING_MAP_QUALITY_H

// How good a point-to-point map is, without a ground truth: the geodesic
// distortion of the map on sampled vertex pairs, how much of the target it
// covers, and the residuals of its functional map (orthogonality: the map is
// near a bijection that keeps areas; commutativity with the Laplacians: it is
// near an isometry).

#include <CGAL/Topological_signatures_3/Shape_matching/Matching_shape.h>
#include <CGAL/Topological_signatures_3/Shape_matching/functional_map.h>
#include <CGAL/Topological_signatures_3/Shape_matching/internal/for_each_dijkstra_run.h>
#include <CGAL/Topological_signatures_3/Shape_matching/internal/matching_parameters.h>
#include <CGAL/Topological_signatures_3/internal/Compact_dijkstra_solver.h>
#include <CGAL/Topological_signatures_3/internal/Compact_graph.h>
#include <CGAL/Topological_signatures_3/parameters.h>

#include <CGAL/tags.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {
namespace Topological_signatures_3 {

/// \ingroup PkgTopologicalSignatures3Matching
/// The quality of a point-to-point map `pi: S -> T` between two unit-area
/// shapes, without a ground truth (see `map_quality()`).  Lower is better for
/// each but `coverage`.  `match_prepared_shapes()` chooses among its candidate
/// maps by `coverage`, among those whose `distortion` is at most 1.5 times the
/// least.
struct Map_quality
{
  /// The mean over pairs of sampled source vertices of
  /// `|d_S(x, y) - d_T(pi(x), pi(y))|`, in units of `sqrt(area)` (so comparable
  /// to the errors of `evaluate_maps()`).
  double distortion = 0;
  /// `||C^T C - I||_F / sqrt(k)` for the `k x k` functional map `C` of `pi`
  /// (`functional_map_of()`): 0 for a bijection that keeps areas.
  double orthogonality = 0;
  /// `||C diag(mu) - diag(lambda) C||_F / ||C||_F`, the eigenvalues divided by
  /// `lambda_k` of the source: 0 for an isometry.
  double commutativity = 0;
  /// The fraction of the target vertices that are the image of a source vertex,
  /// divided by its largest possible value (1, or `n_S / n_T` when the source
  /// has fewer vertices): near 1 for a map close to a bijection, low for one
  /// that sends parts of the source onto one region (the usual way of
  /// nearest-neighbour conversions to fail).
  double coverage = 0;
};

namespace internal {

/// Sampled source vertices and their geodesic distances, computed once per
/// source shape and compared with the distances between their images.
struct Distortion_reference
{
  std::vector<std::size_t> samples;
  Eigen::MatrixXd distances; // samples x samples, +infinity across components
};

/// `m` vertices by farthest-point sampling on `graph`, from the vertex farthest
/// from the first vertex on an edge (another component counts as infinitely far, so each component
/// gets a sample before any gets a second; ties to the smallest index; vertices
/// on no edge are never samples), and their distances.
inline Distortion_reference distortion_reference(const std::shared_ptr<const Compact_graph>& graph, std::size_t m)
{
  const std::size_t n = graph->number_of_vertices();
  Distortion_reference reference;
  std::vector<double> nearest(n, std::numeric_limits<double>::infinity());
  std::size_t start = n;
  for (std::size_t v = 0; v < n; ++v)
    if (graph->offsets[v] == graph->offsets[v + 1])
      nearest[v] = 0; // on no edge
    else if (start == n)
      start = v;
  if (start == n || m == 0) return reference;
  Compact_dijkstra_solver dijkstra(graph);
  std::vector<double> d;
  auto farthest = [&] {
    return static_cast<std::size_t>(std::max_element(nearest.begin(), nearest.end()) - nearest.begin());
  };
  dijkstra(start, d);
  std::vector<double> reached = d;
  for (std::size_t v = 0; v < n; ++v)
    if (!std::isfinite(reached[v])) reached[v] = -1; // the first sample is the farthest of start's component
  std::size_t next = static_cast<std::size_t>(std::max_element(reached.begin(), reached.end()) - reached.begin());
  // Only the distances between samples are kept: row i holds those to the samples before it.
  std::vector<std::vector<double>> to_earlier;
  while (reference.samples.size() < m && nearest[next] > 0) {
    dijkstra(next, d);
    std::vector<double> row;
    for (std::size_t earlier : reference.samples) row.push_back(d[earlier]);
    to_earlier.push_back(std::move(row));
    reference.samples.push_back(next);
    for (std::size_t v = 0; v < n; ++v) nearest[v] = std::min(nearest[v], d[v]);
    next = farthest();
  }
  const Eigen::Index s = static_cast<Eigen::Index>(reference.samples.size());
  reference.distances.setZero(s, s);
  for (Eigen::Index i = 0; i < s; ++i)
    for (Eigen::Index j = 0; j < i; ++j)
      reference.distances(i, j) = reference.distances(j, i) =
          to_earlier[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)];
  return reference;
}

/// The geodesic distortion of `map` on the pairs of `reference`'s samples:
/// one Dijkstra run on the target from the image of each sample but the last.  A pair whose
/// images lie on two components of the target while the samples do not counts
/// its source distance.
template <typename ConcurrencyTag>
double geodesic_distortion(const Distortion_reference& reference, const std::shared_ptr<const Compact_graph>& target,
                           const Point_to_point_map& map)
{
  const std::size_t s = reference.samples.size();
  if (s < 2) return 0;
  std::vector<std::size_t> images(s);
  for (std::size_t i = 0; i < s; ++i) images[i] = map[reference.samples[i]];
  std::vector<double> sums(s, 0.);
  std::vector<std::size_t> counts(s, 0);
  for_each_dijkstra_run<ConcurrencyTag>(
      target, s - 1, 4, 0, [&](std::size_t i) { return images[i]; },
      [&](std::size_t i, const std::vector<double>& d) {
        for (std::size_t j = i + 1; j < s; ++j) {
          const double ds = reference.distances(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j));
          if (!std::isfinite(ds)) continue;
          const double dt = d[images[j]];
          sums[i] += std::isfinite(dt) ? std::abs(ds - dt) : ds;
          ++counts[i];
        }
      });
  double sum = 0;
  std::size_t count = 0;
  for (std::size_t i = 0; i < s; ++i) {
    sum += sums[i];
    count += counts[i];
  }
  return count > 0 ? sum / double(count) : 0.;
}

/// The residuals of the `k x k` functional map of `map`.
inline void functional_map_residuals(const Laplace_beltrami_basis& source, const Laplace_beltrami_basis& target,
                                     const Point_to_point_map& map, Eigen::Index k, Map_quality& quality)
{
  const Eigen::MatrixXd C = functional_map_of(source, target, map, k);
  quality.orthogonality =
      (C.transpose() * C - Eigen::MatrixXd::Identity(k, k)).norm() / std::sqrt(static_cast<double>(k));
  Eigen::VectorXd lambda, mu;
  normalized_eigenvalues(source.eigenvalues, target.eigenvalues, k, lambda, mu);
  const double norm = C.norm();
  quality.commutativity =
      norm > 0 ? (C * mu.asDiagonal() - lambda.asDiagonal() * C).norm() / norm : 0.;
}

inline void check_surface_graph(const Matching_shape& shape, const char* role)
{
  if (!shape.surface_graph ||
      shape.surface_graph->number_of_vertices() != static_cast<std::size_t>(shape.basis.eigenvectors.rows()))
    throw std::invalid_argument(std::string("map_quality: the ") + role +
                                " shape has no surface graph of its vertices (prepare it with "
                                "prepare_matching_shape())");
}

/// The reference of `source`'s `samples` samples, once both shapes are checked to have their graph.
inline Distortion_reference checked_reference(const Matching_shape& source, const Matching_shape& target,
                                              std::size_t samples)
{
  check_surface_graph(source, "source");
  check_surface_graph(target, "target");
  return distortion_reference(source.surface_graph, samples);
}

/// The quality of `map`, from a reference computed once for the source.
template <typename ConcurrencyTag>
Map_quality map_quality(const Matching_shape& source, const Matching_shape& target,
                        const Distortion_reference& reference, const Point_to_point_map& map, Eigen::Index k)
{
  Map_quality quality;
  functional_map_residuals(source.basis, target.basis, map, k, quality); // checks the map
  quality.distortion = geodesic_distortion<ConcurrencyTag>(reference, target.surface_graph, map);
  const std::size_t n = static_cast<std::size_t>(target.basis.eigenvectors.rows());
  std::vector<bool> hit(n, false);
  std::size_t images = 0;
  for (std::size_t t : map)
    if (!hit[t]) {
      hit[t] = true;
      ++images;
    }
  quality.coverage = n > 0 ? double(images) / double(std::min(n, map.size())) : 0.;
  return quality;
}

} // namespace internal

/// \ingroup PkgTopologicalSignatures3Matching
/// The quality of a point-to-point map `source -> target` without a ground
/// truth (`Map_quality`): its geodesic distortion on the pairs of
/// `quality_samples` source vertices chosen by farthest-point sampling
/// (Dijkstra on the shapes' `surface_graph`: one run per sample on each shape),
/// the share of the target it covers, and the orthogonality and commutativity
/// residuals of its functional map of size `functional_map_size`.  Cost: `2 quality_samples` Dijkstra runs and one
/// functional map, a fraction of a second on shapes of 5,000 vertices (far
/// below the cost of one map).  A left-right symmetric flip of a good map is
/// itself a near-isometry and scores as well: the score sees failures, not
/// which of two symmetric maps was found.
///
/// \tparam ConcurrencyTag `CGAL::Sequential_tag` (default), or `CGAL::Parallel_tag`
///         (needs TBB) for the runs on all cores; the result does not depend on it.
/// \param source, target shapes prepared by `prepare_matching_shape()`.
/// \param map by vertex indices, one target index per source vertex.
/// \param np an optional sequence of named parameters among the ones listed below.
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{quality_samples}
///     \cgalParamDescription{the number of sampled source vertices of the distortion}
///     \cgalParamType{an integer}
///     \cgalParamDefault{100}
///     \cgalParamExtra{at least 2; the number of vertices if smaller}
///   \cgalParamNEnd
///   \cgalParamNBegin{functional_map_size}
///     \cgalParamDescription{the size `k` of the functional map of the residuals}
///     \cgalParamType{an integer}
///     \cgalParamDefault{30, or the smaller basis size if smaller}
///     \cgalParamExtra{from 1 to the basis size of both shapes}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// \throws std::invalid_argument when a shape has no surface graph, the map
///         does not send each source vertex to a target vertex, or a named
///         parameter is out of range.
template <typename ConcurrencyTag = CGAL::Sequential_tag,
          typename NamedParameters = parameters::Default_named_parameters>
Map_quality map_quality(const Matching_shape& source, const Matching_shape& target, const Point_to_point_map& map,
                        const NamedParameters& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  const internal::Matching_parameters defaults; // those of the matching
  const int samples = internal::checked_integer(
      choose_parameter(get_parameter(np, internal_np::quality_samples), defaults.quality_samples), "quality_samples",
      2);
  const Eigen::Index basis = std::min(source.basis.eigenvectors.cols(), target.basis.eigenvectors.cols());
  const int k = internal::checked_integer(
      choose_parameter(get_parameter(np, internal_np::functional_map_size),
                       static_cast<int>(std::min<Eigen::Index>(defaults.functional_map_size, basis))),
      "functional_map_size", 1);
  if (k > basis)
    throw std::invalid_argument("functional_map_size is " + std::to_string(k) + ": it must be at most " +
                                std::to_string(basis) + " (the basis size of both shapes)");
  if (map.size() != static_cast<std::size_t>(source.basis.eigenvectors.rows()))
    throw std::invalid_argument("map_quality: the map does not have one entry per source vertex");
  const internal::Distortion_reference reference =
      internal::checked_reference(source, target, static_cast<std::size_t>(samples));
  return internal::map_quality<ConcurrencyTag>(source, target, reference, map, static_cast<Eigen::Index>(k));
}

} // namespace Topological_signatures_3
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIGNATURES_3_SHAPE_MATCHING_MAP_QUALITY_H
