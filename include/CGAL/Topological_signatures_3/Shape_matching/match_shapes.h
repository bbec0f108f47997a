// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_TOPOLOGICAL_SIGNATURES_3_SHAPE_MATCHING_MATCH_SHAPES_H
#define CGAL_TOPOLOGICAL_SIGNATURES_3_SHAPE_MATCHING_MATCH_SHAPES_H

// The whole matching pipeline: per shape, the Laplace-Beltrami basis and the
// probe functions (HKS, WKS, topological signature); per pair, the functional
// map, its point-to-point map, and the refinements.

#include <CGAL/Topological_signatures_3/Shape_matching/Laplace_beltrami_basis.h>
#include <CGAL/Topological_signatures_3/Shape_matching/functional_map.h>
#include <CGAL/Topological_signatures_3/Shape_matching/spectral_descriptors.h>
#include <CGAL/Topological_signatures_3/compute_vertex_signatures.h>
#include <CGAL/Topological_signatures_3/parameters.h>

#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/copy_face_graph.h>
#include <CGAL/tags.h>

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {
namespace Topological_signatures_3 {

/// \ingroup PkgTopologicalSignatures3Matching
/// The parameters of the matching pipeline (defaults: those measured in
/// `doc/Topological_signatures_3/matching.md`).
struct Matching_parameters
{
  int basis_size = 120;        ///< eigenpairs computed per shape (the ZoomOut end size)
  int hks_times = 100;         ///< HKS times computed ...
  int wks_energies = 100;      ///< ... and WKS energies
  int descriptor_stride = 4;   ///< every stride-th HKS and WKS column is a probe function
  int signature_dimension = 10; ///< D of the topological signature
  bool use_signature = true;   ///< the signature components as probe functions
  double signature_weight = 1; ///< weight of each signature probe (each probe has M-norm 1 before it)
  /// One multiplier per probe function (HKS, WKS, then signature columns, as
  /// `learn_probe_weights()` returns them), on top of `signature_weight`; empty: all 1.
  std::vector<double> probe_weights;
  int fmap_size = 30;          ///< k of the estimated functional map
  double commutativity_weight = 1; ///< alpha of estimate_functional_map()
  double descriptor_commutativity_weight = 0.1; ///< beta of estimate_functional_map()
  int operator_stride = 2;     ///< every stride-th probe gives a multiplication operator
  int icp_iterations = 0;      ///< spectral ICP on the estimated map before ZoomOut
  int zoomout_start = 20;      ///< ZoomOut starts from this top-left block (at most `fmap_size`: the smaller is used)
  int zoomout_step = 5;
  bool zoomout = true;
};

/// \ingroup PkgTopologicalSignatures3Matching
/// What the pipeline needs of one shape, computed once per shape (it may be
/// cached): the mesh scaled to unit area (so that the descriptors of shapes of
/// different sizes compare), its basis and its probe functions.
struct Matching_shape
{
  Laplace_beltrami_basis basis;  ///< of the unit-area mesh
  Eigen::MatrixXd hks, wks;      ///< all times / energies, one column each
  Eigen::MatrixXd signatures;    ///< vertices x D (empty when not computed)
  double original_area = 0;      ///< area before scaling
};

/// \ingroup PkgTopologicalSignatures3Matching
/// Computes the `Matching_shape` of a triangle mesh (`CGAL::Surface_mesh`): scales
/// it to unit area, builds its basis, HKS, WKS and, if `with_signature`, the
/// topological signatures (Dijkstra backend, all vertices, `ConcurrencyTag`).
template <typename ConcurrencyTag = CGAL::Parallel_if_available_tag, typename Point>
Matching_shape prepare_matching_shape(const CGAL::Surface_mesh<Point>& mesh, const Matching_parameters& p,
                                      bool with_signature)
{
  Matching_shape shape;
  const Laplace_beltrami_operator original = cotangent_laplacian(mesh);
  shape.original_area = original.area;
  const CGAL::Surface_mesh<Point> scaled = scaled_copy(mesh, 1 / std::sqrt(original.area));
  shape.basis = laplace_beltrami_basis(cotangent_laplacian(scaled), static_cast<std::size_t>(p.basis_size));
  shape.hks = heat_kernel_signatures(shape.basis, p.hks_times);
  shape.wks = wave_kernel_signatures(shape.basis, p.wks_energies);
  if (with_signature) {
    const std::size_t n = scaled.number_of_vertices();
    std::vector<std::vector<double>> rows(n);
    auto map = boost::make_iterator_property_map(rows.begin(), get(boost::vertex_index, scaled));
    compute_vertex_signatures<ConcurrencyTag>(scaled, map, parameters::signature_dimension(p.signature_dimension));
    shape.signatures.resize(static_cast<Eigen::Index>(n), p.signature_dimension);
    for (std::size_t i = 0; i < n; ++i)
      for (int j = 0; j < p.signature_dimension; ++j) {
        const double value = rows[i][static_cast<std::size_t>(j)];
        // +inf would come from another component's point; 0 there carries no information.
        shape.signatures(static_cast<Eigen::Index>(i), j) = std::isfinite(value) ? value : 0.;
      }
  }
  return shape;
}

namespace internal {

/// The numbers of HKS, WKS and signature probe functions that `p` asks, in the
/// order of the columns of `probe_functions()`.
inline std::array<int, 3> probe_function_counts(const Matching_parameters& p)
{
  const int stride = std::max(1, p.descriptor_stride);
  return {(p.hks_times + stride - 1) / stride, (p.wks_energies + stride - 1) / stride,
          p.use_signature ? p.signature_dimension : 0};
}

/// Throws unless `k` (the size of an estimated functional map) is between 2 and
/// the basis size of both shapes; `who` prefixes the message.
inline void check_functional_map_size(const Matching_shape& source, const Matching_shape& target, Eigen::Index k,
                                      const std::string& who)
{
  if (k < 2 || k > static_cast<Eigen::Index>(source.basis.size()) || k > static_cast<Eigen::Index>(target.basis.size()))
    throw std::invalid_argument(who + "the functional map size must be between 2 and the basis size");
}

/// The probe functions of a shape as columns, each of `M`-norm 1 (weighted after).
inline Eigen::MatrixXd probe_functions(const Matching_shape& shape, const Matching_parameters& p)
{
  std::vector<std::pair<Eigen::VectorXd, double>> columns;
  const int stride = std::max(1, p.descriptor_stride);
  for (Eigen::Index j = 0; j < shape.hks.cols(); j += stride) columns.emplace_back(shape.hks.col(j), 1.);
  for (Eigen::Index j = 0; j < shape.wks.cols(); j += stride) columns.emplace_back(shape.wks.col(j), 1.);
  if (p.use_signature) {
    if (shape.signatures.cols() < p.signature_dimension)
      throw std::invalid_argument("the shape was prepared without the signature");
    for (Eigen::Index j = 0; j < p.signature_dimension; ++j)
      columns.emplace_back(shape.signatures.col(j), p.signature_weight);
  }
  if (!p.probe_weights.empty()) {
    if (p.probe_weights.size() != columns.size())
      throw std::invalid_argument(std::to_string(p.probe_weights.size()) + " probe weights for " +
                                  std::to_string(columns.size()) + " probe functions");
    for (std::size_t j = 0; j < columns.size(); ++j) {
      if (!(p.probe_weights[j] > 0) || !std::isfinite(p.probe_weights[j]))
        throw std::invalid_argument("probe weight " + std::to_string(j) + " is not a positive number");
      columns[j].second *= p.probe_weights[j];
    }
  }
  Eigen::MatrixXd f(shape.basis.eigenvectors.rows(), static_cast<Eigen::Index>(columns.size()));
  for (std::size_t j = 0; j < columns.size(); ++j) {
    const Eigen::VectorXd& c = columns[j].first;
    const double norm = std::sqrt(c.dot(shape.basis.mass * c));
    f.col(static_cast<Eigen::Index>(j)) = norm > 0 ? Eigen::VectorXd(c * (columns[j].second / norm)) : c;
  }
  return f;
}

} // namespace internal

/// The maps of one pair.
struct Matching_result
{
  Eigen::MatrixXd functional_map; ///< the estimated one, fmap_size x fmap_size (after ICP if any)
  Point_to_point_map initial;     ///< of the estimated functional map (before ICP)
  Point_to_point_map icp;         ///< after ICP (empty without ICP)
  Point_to_point_map refined;     ///< after ZoomOut (empty without ZoomOut)
  const Point_to_point_map& final_map() const { return !refined.empty() ? refined : !icp.empty() ? icp : initial; }
};

namespace internal {

// Spectral ICP then ZoomOut on `result.functional_map`, as `p` asks.
inline void refine(const Matching_shape& source, const Matching_shape& target, const Matching_parameters& p,
                   Matching_result& result)
{
  const Eigen::Index k = result.functional_map.rows();
  if (p.icp_iterations > 0) {
    result.functional_map = icp_refine(source.basis, target.basis, result.functional_map, p.icp_iterations);
    result.icp = point_to_point_map(source.basis, target.basis, result.functional_map);
  }
  if (p.zoomout) {
    const Eigen::Index k_max = std::min<Eigen::Index>(p.basis_size, std::min(source.basis.size(), target.basis.size()));
    result.refined = zoomout_refine(source.basis, target.basis, result.functional_map,
                                    std::min<Eigen::Index>(p.zoomout_start, k), k_max, p.zoomout_step);
  }
}

} // namespace internal

/// \ingroup PkgTopologicalSignatures3Matching
/// Matches `source` to `target`: the functional map of the probe functions, its
/// point-to-point map, then spectral ICP and ZoomOut as `p` asks.
inline Matching_result match_shapes(const Matching_shape& source, const Matching_shape& target,
                                    const Matching_parameters& p)
{
  const Eigen::Index k = p.fmap_size;
  internal::check_functional_map_size(source, target, k, "");
  const Eigen::MatrixXd FS = internal::probe_functions(source, p), FT = internal::probe_functions(target, p);
  const Eigen::MatrixXd A = spectral_coefficients(source.basis, k, FS);
  const Eigen::MatrixXd B = spectral_coefficients(target.basis, k, FT);
  std::vector<Eigen::MatrixXd> X, Y;
  if (p.descriptor_commutativity_weight > 0)
    for (Eigen::Index j = 0; j < FS.cols(); j += std::max(1, p.operator_stride)) {
      X.push_back(multiplication_operator(source.basis, k, FS.col(j)));
      Y.push_back(multiplication_operator(target.basis, k, FT.col(j)));
    }
  Matching_result result;
  result.functional_map = estimate_functional_map(A, B, source.basis.eigenvalues, target.basis.eigenvalues,
                                                  p.commutativity_weight, X, Y, p.descriptor_commutativity_weight);
  result.initial = point_to_point_map(source.basis, target.basis, result.functional_map);
  internal::refine(source, target, p, result);
  return result;
}

/// \ingroup PkgTopologicalSignatures3Matching
/// Refines a given point-to-point map `S -> T` as `match_shapes()` refines its
/// estimated one, from the functional map of `map` of size `p.fmap_size`.
inline Matching_result refine_point_to_point_map(const Matching_shape& source, const Matching_shape& target,
                                                 const Point_to_point_map& map, const Matching_parameters& p)
{
  Matching_result result;
  result.initial = map;
  result.functional_map = functional_map_of(source.basis, target.basis, map, p.fmap_size);
  internal::refine(source, target, p, result);
  return result;
}

} // namespace Topological_signatures_3
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIGNATURES_3_SHAPE_MATCHING_MATCH_SHAPES_H
