// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_TOPOLOGICAL_SIGNATURES_3_SHAPE_MATCHING_MATCH_SHAPES_H
#define CGAL_TOPOLOGICAL_SIGNATURES_3_SHAPE_MATCHING_MATCH_SHAPES_H

// The whole matching pipeline: per shape, the Laplace-Beltrami basis and the
// probe functions (HKS, WKS, topological signature); per pair, candidate
// functional maps, their point-to-point maps and refinements, and the choice of
// one by their quality without ground truth.

#include <CGAL/Topological_signatures_3/Shape_matching/Laplace_beltrami_basis.h>
#include <CGAL/Topological_signatures_3/Shape_matching/Matching_shape.h>
#include <CGAL/Topological_signatures_3/Shape_matching/functional_map.h>
#include <CGAL/Topological_signatures_3/Shape_matching/internal/unfolded_edge_graph.h>
#include <CGAL/Topological_signatures_3/Shape_matching/map_quality.h>
#include <CGAL/Topological_signatures_3/Shape_matching/internal/Scaled_point_map.h>
#include <CGAL/Topological_signatures_3/Shape_matching/internal/matching_parameters.h>
#include <CGAL/Topological_signatures_3/Shape_matching/spectral_descriptors.h>
#include <CGAL/Topological_signatures_3/compute_vertex_signatures.h>
#include <CGAL/Topological_signatures_3/internal/vertices_by_index.h>
#include <CGAL/Topological_signatures_3/parameters.h>

#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/boost/graph/properties.h>
#include <CGAL/tags.h>

#include <boost/property_map/property_map.hpp>

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Topological_signatures_3 {

/// \ingroup PkgTopologicalSignatures3Matching
/// One of the maps that `match_prepared_shapes()` compares.
struct Matching_candidate
{
  /// What it was estimated with: "signature" or "no signature", then ", given
  /// weights" or ", unit weights" when probe weights were given; the last may
  /// be the first one's, then ", flipped": its left-right flip, when the target
  /// shows an intrinsic symmetry.  Without `compare_candidates`, the one
  /// candidate is "as given"; the refined map of `refine_point_to_point_map()`
  /// is "given map".
  std::string name;
  /// Its last map: ZoomOut's (to `candidate_basis_size` functions when given),
  /// else ICP's, else the initial one.
  Point_to_point_map map;
  Map_quality quality;    ///< of `map`
};

/// \ingroup PkgTopologicalSignatures3Matching
/// The maps of one pair, by vertex indices (see `Point_to_point_map`): those of
/// the chosen candidate, its quality, and every candidate compared.
struct Matching_result
{
  Eigen::MatrixXd functional_map; ///< the estimated one, `functional_map_size` squared (after ICP if any)
  Point_to_point_map initial;     ///< of the estimated functional map (before ICP)
  Point_to_point_map icp;         ///< after ICP (empty without ICP)
  Point_to_point_map refined;     ///< after ZoomOut (empty without ZoomOut)
  Map_quality quality;            ///< of `final_map()`
  /// The candidates compared, in the order built (the first is the map of the
  /// named parameters as given); one without `compare_candidates`.  The chosen
  /// one's map is `final_map()`, except with `candidate_basis_size`, where
  /// `final_map()` is its ZoomOut carried on to the whole basis.
  std::vector<Matching_candidate> candidates;
  std::size_t chosen = 0; ///< the index in `candidates` of the map returned
  /// The last map computed: ZoomOut's, else ICP's, else the initial one.
  const Point_to_point_map& final_map() const { return !refined.empty() ? refined : !icp.empty() ? icp : initial; }
};

/// \ingroup PkgTopologicalSignatures3Matching
/// The numbers of HKS, WKS and signature probe functions that the named
/// parameters ask, in the order of the `probe_weights` named parameter (the
/// weights that `learn_probe_weights()` returns).
///
/// \param np an optional sequence of named parameters among the ones listed
///        below, whose defaults give {25, 25, 10}; the other named parameters
///        of `match_shapes()` are checked but not used.
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{hks_times}
///     \cgalParamDescription{the number of times of the heat kernel signature, log-spaced (see `heat_kernel_signatures()`)}
///     \cgalParamType{a positive integer}
///     \cgalParamDefault{100}
///   \cgalParamNEnd
///   \cgalParamNBegin{wks_energies}
///     \cgalParamDescription{the number of energies of the wave kernel signature (see `wave_kernel_signatures()`)}
///     \cgalParamType{a positive integer}
///     \cgalParamDefault{100}
///   \cgalParamNEnd
///   \cgalParamNBegin{descriptor_stride}
///     \cgalParamDescription{every `descriptor_stride`-th HKS and WKS column is a probe function}
///     \cgalParamType{a positive integer}
///     \cgalParamDefault{4}
///   \cgalParamNEnd
///   \cgalParamNBegin{use_signature}
///     \cgalParamDescription{whether the components of the topological signature of the vertices
///                           (`compute_vertex_signatures()` on the unit-area mesh, Dijkstra backend) are probe functions}
///     \cgalParamType{Boolean}
///     \cgalParamDefault{`true`}
///   \cgalParamNEnd
///   \cgalParamNBegin{signature_dimension}
///     \cgalParamDescription{the number of components of the signature, each a probe function}
///     \cgalParamType{a positive integer}
///     \cgalParamDefault{10}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
template <typename NamedParameters = parameters::Default_named_parameters>
std::array<std::size_t, 3> probe_function_counts(const NamedParameters& np = parameters::default_values())
{
  return internal::probe_function_counts(internal::matching_parameters(np));
}

namespace internal {

/// The shape of `mesh` under the points of `vpm` and the indices of `vim`.
/// `np` may hold the `number_of_threads` and the `progress_callback` of the signatures.
template <typename ConcurrencyTag, typename TriangleMesh, typename VertexPointMap, typename VertexIndexMap,
          typename NamedParameters = parameters::Default_named_parameters>
Matching_shape prepare_matching_shape(const TriangleMesh& mesh, const Matching_parameters& p, VertexPointMap vpm,
                                      VertexIndexMap vim, const NamedParameters& np = parameters::default_values())
{
  Matching_shape shape;
  const Laplace_beltrami_operator original =
      cotangent_laplacian(mesh, parameters::vertex_point_map(vpm).vertex_index_map(vim));
  shape.original_area = original.area;
  const Scaled_point_map<VertexPointMap> scaled(vpm, 1 / std::sqrt(original.area));
  shape.basis =
      laplace_beltrami_basis(cotangent_laplacian(mesh, parameters::vertex_point_map(scaled).vertex_index_map(vim)),
                             static_cast<std::size_t>(p.basis_size));
  shape.surface_graph = unfolded_edge_graph(mesh, parameters::vertex_point_map(scaled).vertex_index_map(vim));
  shape.hks = heat_kernel_signatures(shape.basis, p.hks_times);
  shape.wks = wave_kernel_signatures(shape.basis, p.wks_energies);
  if (p.use_signature) {
    const std::size_t n = static_cast<std::size_t>(num_vertices(mesh));
    std::vector<std::vector<double>> rows(n);
    const auto signature_np =
        parameters::signature_dimension(p.signature_dimension)
            .vertex_point_map(scaled)
            .vertex_index_map(vim)
            .number_of_threads(
                parameters::choose_parameter(parameters::get_parameter(np, internal_np::number_of_threads), 0));
    const auto row_map = boost::make_iterator_property_map(rows.begin(), vim);
    bool complete;
    if constexpr (!parameters::is_default_parameter<NamedParameters, internal_np::progress_callback_t>::value)
      complete = compute_vertex_signatures<ConcurrencyTag>(
          mesh, row_map, signature_np.progress_callback(parameters::get_parameter(np, internal_np::progress_callback)));
    else
      complete = compute_vertex_signatures<ConcurrencyTag>(mesh, row_map, signature_np);
    if (!complete) return shape; // without signatures: match_shapes() refuses it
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

/// Throws unless `k` (the size of an estimated functional map) is at most the
/// basis size of both shapes; `who` prefixes the message.
inline void check_functional_map_size(const Matching_shape& source, const Matching_shape& target, Eigen::Index k,
                                      const std::string& who)
{
  if (k < 2 || k > static_cast<Eigen::Index>(source.basis.size()) || k > static_cast<Eigen::Index>(target.basis.size()))
    throw std::invalid_argument(who + "functional_map_size is " + std::to_string(k) +
                                ": it must be between 2 and the basis size of both shapes (" +
                                std::to_string(source.basis.size()) + ", " + std::to_string(target.basis.size()) + ")");
}

/// The probe functions of a shape as columns, each of `M`-norm 1 (weighted after).
inline Eigen::MatrixXd probe_functions(const Matching_shape& shape, const Matching_parameters& p)
{
  std::vector<std::pair<Eigen::VectorXd, double>> columns;
  const int stride = p.descriptor_stride;
  for (Eigen::Index j = 0; j < shape.hks.cols(); j += stride) columns.emplace_back(shape.hks.col(j), 1.);
  for (Eigen::Index j = 0; j < shape.wks.cols(); j += stride) columns.emplace_back(shape.wks.col(j), 1.);
  if (p.use_signature) {
    if (shape.signatures.cols() < p.signature_dimension)
      throw std::invalid_argument("use_signature: the shape was prepared without the signature, or with a smaller "
                                  "signature_dimension");
    for (Eigen::Index j = 0; j < p.signature_dimension; ++j)
      columns.emplace_back(shape.signatures.col(j), p.signature_weight);
  }
  if (!p.probe_weights.empty()) {
    // matching_parameters() counted them from the named parameters; the shape
    // may have been prepared with others.
    if (p.probe_weights.size() != columns.size())
      throw std::invalid_argument("probe_weights has " + std::to_string(p.probe_weights.size()) + " weights for the " +
                                  std::to_string(columns.size()) + " probe functions of the shape (prepared with "
                                  "other hks_times or wks_energies?)");
    for (std::size_t j = 0; j < columns.size(); ++j) columns[j].second *= p.probe_weights[j];
  }
  Eigen::MatrixXd f(shape.basis.eigenvectors.rows(), static_cast<Eigen::Index>(columns.size()));
  for (std::size_t j = 0; j < columns.size(); ++j) {
    const Eigen::VectorXd& c = columns[j].first;
    const double norm = std::sqrt(c.dot(shape.basis.mass * c));
    f.col(static_cast<Eigen::Index>(j)) = norm > 0 ? Eigen::VectorXd(c * (columns[j].second / norm)) : c;
  }
  return f;
}

// Spectral ICP then ZoomOut on `result.functional_map`, as `p` asks.
template <typename ConcurrencyTag>
void refine(const Matching_shape& source, const Matching_shape& target, const Matching_parameters& p,
            Matching_result& result)
{
  const Eigen::Index k = result.functional_map.rows();
  if (p.icp_iterations > 0) {
    result.functional_map =
        icp_refine<ConcurrencyTag>(source.basis, target.basis, result.functional_map, p.icp_iterations);
    result.icp = point_to_point_map<ConcurrencyTag>(source.basis, target.basis, result.functional_map);
  }
  if (p.use_zoomout) {
    const Eigen::Index k_max =
        std::min<Eigen::Index>(p.basis_size, std::min(source.basis.size(), target.basis.size()));
    result.refined = zoomout_refine<ConcurrencyTag>(source.basis, target.basis, result.functional_map,
                                                    std::min<Eigen::Index>(p.zoomout_start, k), k_max, p.zoomout_step);
  }
}

// The estimated functional map of the weighted probes; `target_coefficients`
// receives the probes' coefficients on the target basis.
inline Eigen::MatrixXd estimated_functional_map(const Matching_shape& source, const Matching_shape& target,
                                                const Matching_parameters& p, Eigen::MatrixXd& target_coefficients)
{
  const Eigen::Index k = p.functional_map_size;
  const Eigen::MatrixXd FS = probe_functions(source, p), FT = probe_functions(target, p);
  const Eigen::MatrixXd A = spectral_coefficients(source.basis, k, FS);
  target_coefficients = spectral_coefficients(target.basis, k, FT);
  std::vector<Eigen::MatrixXd> X, Y;
  if (p.descriptor_commutativity_weight > 0)
    for (Eigen::Index j = 0; j < FS.cols(); j += p.operator_stride) {
      X.push_back(multiplication_operator(source.basis, k, FS.col(j)));
      Y.push_back(multiplication_operator(target.basis, k, FT.col(j)));
    }
  return estimate_functional_map(A, target_coefficients, source.basis.eigenvalues, target.basis.eigenvalues,
                                 p.commutativity_weight, X, Y, p.descriptor_commutativity_weight);
}

// The signs of a left-right intrinsic symmetry R of the target on its first k
// eigenfunctions (R phi_j = +-phi_j), from the probes' coefficients B (k x q):
// the probes are intrinsic, so R keeps them, and their coefficients on an
// antisymmetric eigenfunction vanish.  An eigenfunction is taken as
// antisymmetric when its probe energy is below a fifth of the median one (on
// symmetric shapes such as TOSCA's cats the antisymmetric ones are below 0.08 of
// it, the symmetric ones above 0.4).  Empty when none is.
inline Eigen::VectorXd symmetry_signs(const Eigen::MatrixXd& B)
{
  const Eigen::Index k = B.rows();
  if (k < 3) return Eigen::VectorXd();
  std::vector<double> energy(static_cast<std::size_t>(k - 1));
  for (Eigen::Index j = 1; j < k; ++j) energy[static_cast<std::size_t>(j - 1)] = B.row(j).norm();
  std::vector<double> sorted = energy;
  std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
  const double median = sorted[sorted.size() / 2];
  Eigen::VectorXd signs = Eigen::VectorXd::Ones(k);
  bool flipped = false;
  for (Eigen::Index j = 1; j < k; ++j)
    if (energy[static_cast<std::size_t>(j - 1)] < 0.2 * median) {
      signs[j] = -1;
      flipped = true;
    }
  return flipped ? signs : Eigen::VectorXd();
}

// The maps of functional map `C`: its point-to-point map, refined.
template <typename ConcurrencyTag>
Matching_result maps_of_functional_map(const Matching_shape& source, const Matching_shape& target,
                                       const Matching_parameters& p, const Eigen::MatrixXd& C)
{
  Matching_result result;
  result.functional_map = C;
  result.initial = point_to_point_map<ConcurrencyTag>(source.basis, target.basis, C);
  refine<ConcurrencyTag>(source, target, p, result);
  return result;
}

// The probe settings of the candidates: as given, with the signature switched
// (off, or on when both shapes have it), and each with unit weights when
// weights were given.  The first is `p`.
inline std::vector<std::pair<std::string, Matching_parameters>>
candidate_parameters(const Matching_shape& source, const Matching_shape& target, const Matching_parameters& p)
{
  const std::size_t signature = static_cast<std::size_t>(p.signature_dimension);
  const bool both_have_signature = source.signatures.cols() >= p.signature_dimension &&
                                   target.signatures.cols() >= p.signature_dimension;
  std::vector<Matching_parameters> settings{p};
  if (p.use_signature || both_have_signature) {
    Matching_parameters other = p;
    other.use_signature = !p.use_signature;
    if (!p.probe_weights.empty()) {
      if (p.use_signature)
        other.probe_weights.resize(p.probe_weights.size() - signature);
      else
        other.probe_weights.resize(p.probe_weights.size() + signature, 1.);
    }
    settings.push_back(other);
  }
  if (!p.probe_weights.empty())
    for (std::size_t i = 0, given = settings.size(); i < given; ++i) {
      Matching_parameters unit = settings[i];
      unit.probe_weights.clear();
      settings.push_back(unit);
    }
  std::vector<std::pair<std::string, Matching_parameters>> named;
  for (const Matching_parameters& q : settings) {
    std::string name = q.use_signature ? "signature" : "no signature";
    if (!p.probe_weights.empty()) name += q.probe_weights.empty() ? ", unit weights" : ", given weights";
    named.emplace_back(name, q);
  }
  return named;
}

// The candidate of largest coverage among those whose geodesic distortion is at
// most 1.5 times the least (the first on ties).  On TOSCA the candidates'
// distortions differ less than the distortion of the true map differs from 0
// (its poses are far from isometric), so the distortion only rules out the
// maps that fail on a whole part; between the others, the nearest to a
// bijection is the most accurate most often (see matching.md).
inline std::size_t chosen_candidate(const std::vector<Matching_candidate>& candidates)
{
  double least = candidates.front().quality.distortion;
  for (const Matching_candidate& c : candidates) least = std::min(least, c.quality.distortion);
  std::size_t chosen = candidates.size();
  for (std::size_t i = 0; i < candidates.size(); ++i)
    if (candidates[i].quality.distortion <= 1.5 * least &&
        (chosen == candidates.size() || candidates[i].quality.coverage > candidates[chosen].quality.coverage))
      chosen = i;
  return chosen;
}

// The candidates of `p` (one without `compare_candidates`), each estimated,
// converted, refined and scored; the result is the chosen one.
template <typename ConcurrencyTag>
Matching_result match_prepared_shapes(const Matching_shape& source, const Matching_shape& target,
                                      const Matching_parameters& p)
{
  check_functional_map_size(source, target, p.functional_map_size, "");
  const Distortion_reference reference =
      checked_reference(source, target, static_cast<std::size_t>(p.quality_samples));
  const std::vector<std::pair<std::string, Matching_parameters>> settings =
      p.compare_candidates ? candidate_parameters(source, target, p)
                           : std::vector<std::pair<std::string, Matching_parameters>>{{"as given", p}};
  std::vector<Matching_result> results;
  std::vector<Matching_candidate> candidates;
  // With candidate_basis_size, the candidates' ZoomOut stops there, and only the
  // chosen one's goes on to the whole basis.
  const Eigen::Index k_max = std::min<Eigen::Index>(p.basis_size, std::min(source.basis.size(), target.basis.size()));
  const bool screened = p.compare_candidates && p.use_zoomout && p.candidate_basis_size > 0 &&
                        p.candidate_basis_size < k_max;
  auto add = [&](const std::string& name, Matching_parameters q, const Eigen::MatrixXd& C) {
    if (screened) q.basis_size = p.candidate_basis_size;
    results.push_back(maps_of_functional_map<ConcurrencyTag>(source, target, q, C));
    candidates.push_back({name, results.back().final_map(),
                          internal::map_quality<ConcurrencyTag>(source, target, reference, results.back().final_map(),
                                                                p.functional_map_size)});
  };
  Eigen::MatrixXd first, first_coefficients;
  for (std::size_t i = 0; i < settings.size(); ++i) {
    Eigen::MatrixXd B;
    const Eigen::MatrixXd C = estimated_functional_map(source, target, settings[i].second, B);
    add(settings[i].first, settings[i].second, C);
    if (i == 0) {
      first = C;
      first_coefficients = std::move(B);
    }
  }
  if (p.compare_candidates) {
    const Eigen::VectorXd signs = symmetry_signs(first_coefficients);
    if (signs.size() > 0) add(settings[0].first + ", flipped", p, first * signs.asDiagonal());
  }
  const std::size_t chosen = chosen_candidate(candidates);
  Matching_result result = std::move(results[chosen]);
  result.quality = candidates[chosen].quality;
  if (screened) {
    const Eigen::Index k = p.candidate_basis_size;
    result.refined =
        zoomout_refine<ConcurrencyTag>(source.basis, target.basis,
                                       functional_map_of(source.basis, target.basis, result.refined, k), k, k_max,
                                       p.zoomout_step);
    result.quality = internal::map_quality<ConcurrencyTag>(source, target, reference, result.refined,
                                                           p.functional_map_size);
  }
  result.candidates = std::move(candidates);
  result.chosen = chosen;
  return result;
}

} // namespace internal

/// \ingroup PkgTopologicalSignatures3Matching
/// Computes the `Matching_shape` of a triangle mesh: scales it to unit area
/// (through its vertex point map: the mesh is not copied), builds its
/// Laplace-Beltrami basis, its HKS and WKS and, with `use_signature`, the
/// topological signatures of all its vertices (`compute_vertex_signatures()`,
/// Dijkstra backend).  With `match_prepared_shapes()`, the two stages of
/// `match_shapes()`, for a caller that prepares each shape once and matches it
/// several times.
///
/// \tparam ConcurrencyTag `CGAL::Sequential_tag` (default), or `CGAL::Parallel_tag`
///         (needs TBB) to compute the signatures on all cores; the result does
///         not depend on it.
/// \tparam TriangleMesh a model of `FaceListGraph` whose faces are triangles.
/// \tparam NamedParameters a sequence of named parameters.
///
/// \param mesh the mesh; its connected components and degenerate triangles are
///        handled as by `cotangent_laplacian()`.
/// \param np an optional sequence of named parameters among the ones listed
///        below; the other named parameters of `match_shapes()` are checked
///        (the same sequence may be given to both functions) but not used.
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{basis_size}
///     \cgalParamDescription{the number of Laplace-Beltrami eigenpairs computed}
///     \cgalParamType{an integer}
///     \cgalParamDefault{120}
///     \cgalParamExtra{at least 2, and below the number of vertices on a non-degenerate triangle}
///   \cgalParamNEnd
///   \cgalParamNBegin{hks_times}
///     \cgalParamDescription{the number of times of the heat kernel signature (see `heat_kernel_signatures()`)}
///     \cgalParamType{a positive integer}
///     \cgalParamDefault{100}
///   \cgalParamNEnd
///   \cgalParamNBegin{wks_energies}
///     \cgalParamDescription{the number of energies of the wave kernel signature (see `wave_kernel_signatures()`)}
///     \cgalParamType{a positive integer}
///     \cgalParamDefault{100}
///   \cgalParamNEnd
///   \cgalParamNBegin{use_signature}
///     \cgalParamDescription{whether the topological signatures are computed}
///     \cgalParamType{Boolean}
///     \cgalParamDefault{`true`}
///   \cgalParamNEnd
///   \cgalParamNBegin{signature_dimension}
///     \cgalParamDescription{the number of components of the signatures}
///     \cgalParamType{a positive integer}
///     \cgalParamDefault{10}
///   \cgalParamNEnd
///   \cgalParamNBegin{number_of_threads}
///     \cgalParamDescription{the largest number of threads of the signatures, with `CGAL::Parallel_tag`}
///     \cgalParamType{an integer}
///     \cgalParamDefault{0 (all cores)}
///   \cgalParamNEnd
///   \cgalParamNBegin{progress_callback}
///     \cgalParamDescription{called as the signatures progress, as in `compute_vertex_signatures()`:
///                           `callback(done, total)` base vertices; returning `false` stops them, and the
///                           shape is returned without signatures (which `match_shapes()` refuses)}
///     \cgalParamType{a callable as `bool callback(std::size_t, std::size_t)`}
///     \cgalParamDefault{none}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{a property map associating points to the vertices of `mesh`}
///     \cgalParamType{a class model of `ReadablePropertyMap` with `boost::graph_traits<TriangleMesh>::%vertex_descriptor`
///                    as key type and `%Point_3` as value type}
///     \cgalParamDefault{`boost::get(CGAL::vertex_point, mesh)`}
///     \cgalParamExtra{If this parameter is omitted, an internal property map for `CGAL::vertex_point_t`
///                     must be available in `TriangleMesh`.}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_index_map}
///     \cgalParamDescription{a property map associating to each vertex of `mesh` a unique index between `0` and
///                           `num_vertices(mesh) - 1`: the row of the vertex in the matrices of the shape}
///     \cgalParamType{a class model of `ReadablePropertyMap` with `boost::graph_traits<TriangleMesh>::%vertex_descriptor`
///                    as key type and `std::size_t` as value type}
///     \cgalParamDefault{an automatically indexed internal map}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// \throws std::invalid_argument for a bad named parameter (naming it), before
///         any computation; for a face that is not a triangle, a basis size not
///         below the number of vertices, or a vertex index map that does not
///         number the vertices from 0 without gaps.
/// \throws std::runtime_error when the eigensolver does not converge.
template <typename ConcurrencyTag = CGAL::Sequential_tag, typename TriangleMesh,
          typename NamedParameters = parameters::Default_named_parameters>
Matching_shape prepare_matching_shape(const TriangleMesh& mesh,
                                      const NamedParameters& np = parameters::default_values())
{
  const internal::Matching_parameters p = internal::matching_parameters(np);
  const auto vpm = parameters::choose_parameter(parameters::get_parameter(np, ::CGAL::internal_np::vertex_point),
                                                get_const_property_map(vertex_point, mesh));
  const auto vim = CGAL::get_initialized_vertex_index_map(mesh, np);
  internal::vertices_by_index(mesh, vim); // refuses gaps and repeats before any work
  return internal::prepare_matching_shape<ConcurrencyTag>(mesh, p, vpm, vim, np);
}

/// \ingroup PkgTopologicalSignatures3Matching
/// Matches two prepared shapes, `source` to `target`: the functional map that
/// preserves the probe functions (HKS, WKS and signature components, each of
/// `M`-norm 1 then weighted) and commutes with the Laplacians and the
/// multiplication operators of the probes (`estimate_functional_map()`), its
/// point-to-point map, then spectral ICP and ZoomOut as the named parameters ask.
///
/// With `compare_candidates` (the default) it does so for several candidates
/// and returns one, chosen by `map_quality()` without ground truth: the probes
/// as given; with the signature switched (off, or on when both shapes carry
/// it); each of these with unit weights when `probe_weights` are given; and the
/// first one flipped left-right (its functional map times the signs of the
/// target's eigenfunctions under an intrinsic symmetry, the ones on which the
/// probes have almost no energy), when the target shows one.  Among the
/// candidates whose geodesic distortion is at most 1.5 times the least, the one
/// of widest coverage is chosen (see `Map_quality`).  The cost is that of one
/// map per candidate: 2 or 3 without probe weights, 4 or 5 with them (half as
/// many when the signature cannot be switched on: shapes prepared without it).
/// With `candidate_basis_size`, the candidates are refined and compared on
/// that many functions only and the chosen one is then refined on: on TOSCA,
/// 60 functions of 120 take half the time for a slightly less accurate choice.
///
/// \tparam ConcurrencyTag `CGAL::Sequential_tag` (default), or `CGAL::Parallel_tag`
///         (needs TBB) for the nearest-neighbour searches on all cores; the
///         result does not depend on it.
/// \tparam NamedParameters a sequence of named parameters.
///
/// \param source, target shapes prepared by `prepare_matching_shape()` with the
///        same `hks_times`, `wks_energies` and, with `use_signature`, a
///        `signature_dimension` at least the one given here.
/// \param np an optional sequence of named parameters among the ones listed
///        below (those of `match_shapes()` but its vertex maps).
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{basis_size}
///     \cgalParamDescription{where ZoomOut ends (at most the size of the prepared bases: the smaller is used)}
///     \cgalParamType{a positive integer}
///     \cgalParamDefault{120}
///   \cgalParamNEnd
///   \cgalParamNBegin{hks_times}
///     \cgalParamDescription{the number of HKS times the shapes were prepared with (it counts the probe weights)}
///     \cgalParamType{a positive integer}
///     \cgalParamDefault{100}
///   \cgalParamNEnd
///   \cgalParamNBegin{wks_energies}
///     \cgalParamDescription{the number of WKS energies the shapes were prepared with (it counts the probe weights)}
///     \cgalParamType{a positive integer}
///     \cgalParamDefault{100}
///   \cgalParamNEnd
///   \cgalParamNBegin{descriptor_stride}
///     \cgalParamDescription{every `descriptor_stride`-th HKS and WKS column is a probe function}
///     \cgalParamType{a positive integer}
///     \cgalParamDefault{4}
///   \cgalParamNEnd
///   \cgalParamNBegin{use_signature}
///     \cgalParamDescription{whether the components of the topological signature of the vertices
///                           (`compute_vertex_signatures()` on the unit-area mesh, Dijkstra backend) are probe functions}
///     \cgalParamType{Boolean}
///     \cgalParamDefault{`true`}
///   \cgalParamNEnd
///   \cgalParamNBegin{signature_dimension}
///     \cgalParamDescription{the number of components of the signature, each a probe function}
///     \cgalParamType{a positive integer}
///     \cgalParamDefault{10}
///   \cgalParamNEnd
///   \cgalParamNBegin{signature_weight}
///     \cgalParamDescription{the weight of each signature probe (each probe has `M`-norm 1 before it)}
///     \cgalParamType{`double`}
///     \cgalParamDefault{1}
///     \cgalParamExtra{finite and non-negative}
///   \cgalParamNEnd
///   \cgalParamNBegin{probe_weights}
///     \cgalParamDescription{one multiplier per probe function, HKS then WKS then signature columns
///                           (as `probe_function_counts()` counts them and `learn_probe_weights()` returns them),
///                           on top of `signature_weight`}
///     \cgalParamType{a range of `double`, e.g. `std::vector<double>` (copied; `std::cref()` avoids the copy)}
///     \cgalParamDefault{empty: all 1}
///     \cgalParamExtra{one finite positive weight per probe function}
///   \cgalParamNEnd
///   \cgalParamNBegin{functional_map_size}
///     \cgalParamDescription{the size `k` of the estimated functional map}
///     \cgalParamType{an integer}
///     \cgalParamDefault{30, or `basis_size` if smaller}
///     \cgalParamExtra{from 2 to `basis_size`}
///   \cgalParamNEnd
///   \cgalParamNBegin{commutativity_weight}
///     \cgalParamDescription{the weight `alpha` of the commutativity with the Laplacians, on eigenvalues divided by
///                           the `k`-th of the source (see `estimate_functional_map()`)}
///     \cgalParamType{`double`}
///     \cgalParamDefault{1}
///     \cgalParamExtra{finite and non-negative}
///   \cgalParamNEnd
///   \cgalParamNBegin{descriptor_commutativity_weight}
///     \cgalParamDescription{the weight `beta` of the commutativity with the multiplication operators of the probes;
///                           0 leaves that term out}
///     \cgalParamType{`double`}
///     \cgalParamDefault{0.1}
///     \cgalParamExtra{finite and non-negative}
///   \cgalParamNEnd
///   \cgalParamNBegin{operator_stride}
///     \cgalParamDescription{every `operator_stride`-th probe function gives a multiplication operator}
///     \cgalParamType{a positive integer}
///     \cgalParamDefault{2}
///   \cgalParamNEnd
///   \cgalParamNBegin{icp_iterations}
///     \cgalParamDescription{the number of spectral ICP iterations on the estimated map, before ZoomOut}
///     \cgalParamType{a non-negative integer}
///     \cgalParamDefault{0}
///   \cgalParamNEnd
///   \cgalParamNBegin{use_zoomout}
///     \cgalParamDescription{whether the map is refined by ZoomOut}
///     \cgalParamType{Boolean}
///     \cgalParamDefault{`true`}
///   \cgalParamNEnd
///   \cgalParamNBegin{zoomout_start}
///     \cgalParamDescription{ZoomOut starts from this top-left block of the estimated functional map}
///     \cgalParamType{a positive integer}
///     \cgalParamDefault{20}
///     \cgalParamExtra{the smaller of it and `functional_map_size` is used}
///   \cgalParamNEnd
///   \cgalParamNBegin{zoomout_step}
///     \cgalParamDescription{the growth of the functional map at each ZoomOut step}
///     \cgalParamType{a positive integer}
///     \cgalParamDefault{5}
///   \cgalParamNEnd
///   \cgalParamNBegin{compare_candidates}
///     \cgalParamDescription{whether several candidate maps are computed and one chosen by its quality (see
///                           `match_prepared_shapes()`); `false`: the one map of the parameters as given}
///     \cgalParamType{Boolean}
///     \cgalParamDefault{`true`}
///   \cgalParamNEnd
///   \cgalParamNBegin{candidate_basis_size}
///     \cgalParamDescription{with `compare_candidates` and ZoomOut: the candidates' ZoomOut stops at this many
///                           functions, they are compared there, and only the chosen one's goes on to `basis_size`
///                           (about half the time, a slightly less accurate choice: see matching.md); 0: every
///                           candidate is refined to `basis_size`}
///     \cgalParamType{an integer}
///     \cgalParamDefault{0}
///     \cgalParamExtra{0, or between the ZoomOut start and `basis_size`}
///   \cgalParamNEnd
///   \cgalParamNBegin{quality_samples}
///     \cgalParamDescription{the number of sampled source vertices of the geodesic distortion (see `map_quality()`)}
///     \cgalParamType{an integer}
///     \cgalParamDefault{100}
///     \cgalParamExtra{at least 2}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// \return the maps by vertex indices: entry `i` of each is the index of the
///         image of source vertex `i`, in the vertex index maps the shapes were
///         prepared with.
/// \throws std::invalid_argument for a bad named parameter (naming it), a
///         functional map larger than a basis, probe weights that do not fit
///         the shapes' probe functions, a shape prepared without the signature
///         when `use_signature` is `true`, or a shape without its
///         `surface_graph` (the quality of the map needs it, also without
///         `compare_candidates`).
/// \throws std::overflow_error when the estimated functional map is not finite
///         (descriptors or weights whose squares overflow).
template <typename ConcurrencyTag = CGAL::Sequential_tag,
          typename NamedParameters = parameters::Default_named_parameters>
Matching_result match_prepared_shapes(const Matching_shape& source, const Matching_shape& target,
                                      const NamedParameters& np = parameters::default_values())
{
  return internal::match_prepared_shapes<ConcurrencyTag>(source, target, internal::matching_parameters(np));
}

/// \ingroup PkgTopologicalSignatures3Matching
/// Refines a given point-to-point map `source -> target` as
/// `match_prepared_shapes()` refines its estimated one: from the functional map
/// of `map` (`functional_map_of()`, of size `functional_map_size`), spectral ICP
/// then ZoomOut.  `initial` of the result is `map`.
///
/// \tparam ConcurrencyTag as for `match_prepared_shapes()`.
/// \param source, target prepared shapes (the signatures are not used).
/// \param map by vertex indices, one target index per source vertex.
/// \param np an optional sequence of named parameters among the ones listed
///        below; the other named parameters of `match_shapes()` are checked but
///        not used.
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{basis_size}
///     \cgalParamDescription{where ZoomOut ends (at most the size of the prepared bases: the smaller is used)}
///     \cgalParamType{a positive integer}
///     \cgalParamDefault{120}
///   \cgalParamNEnd
///   \cgalParamNBegin{functional_map_size}
///     \cgalParamDescription{the size `k` of the estimated functional map}
///     \cgalParamType{an integer}
///     \cgalParamDefault{30, or `basis_size` if smaller}
///     \cgalParamExtra{from 2 to `basis_size`}
///   \cgalParamNEnd
///   \cgalParamNBegin{icp_iterations}
///     \cgalParamDescription{the number of spectral ICP iterations on the estimated map, before ZoomOut}
///     \cgalParamType{a non-negative integer}
///     \cgalParamDefault{0}
///   \cgalParamNEnd
///   \cgalParamNBegin{use_zoomout}
///     \cgalParamDescription{whether the map is refined by ZoomOut}
///     \cgalParamType{Boolean}
///     \cgalParamDefault{`true`}
///   \cgalParamNEnd
///   \cgalParamNBegin{zoomout_start}
///     \cgalParamDescription{ZoomOut starts from this top-left block of the estimated functional map}
///     \cgalParamType{a positive integer}
///     \cgalParamDefault{20}
///     \cgalParamExtra{the smaller of it and `functional_map_size` is used}
///   \cgalParamNEnd
///   \cgalParamNBegin{zoomout_step}
///     \cgalParamDescription{the growth of the functional map at each ZoomOut step}
///     \cgalParamType{a positive integer}
///     \cgalParamDefault{5}
///   \cgalParamNEnd
///   \cgalParamNBegin{quality_samples}
///     \cgalParamDescription{the number of sampled source vertices of the geodesic distortion (see `map_quality()`)}
///     \cgalParamType{an integer}
///     \cgalParamDefault{100}
///     \cgalParamExtra{at least 2}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// \throws std::invalid_argument for a bad named parameter, a map that does
///         not send each source vertex to a target vertex, or a shape without
///         its `surface_graph`.
template <typename ConcurrencyTag = CGAL::Sequential_tag,
          typename NamedParameters = parameters::Default_named_parameters>
Matching_result refine_point_to_point_map(const Matching_shape& source, const Matching_shape& target,
                                          const Point_to_point_map& map,
                                          const NamedParameters& np = parameters::default_values())
{
  const internal::Matching_parameters p = internal::matching_parameters(np);
  const internal::Distortion_reference reference =
      internal::checked_reference(source, target, static_cast<std::size_t>(p.quality_samples));
  Matching_result result;
  result.initial = map;
  result.functional_map = functional_map_of(source.basis, target.basis, map, p.functional_map_size);
  internal::refine<ConcurrencyTag>(source, target, p, result);
  result.quality = internal::map_quality<ConcurrencyTag>(source, target, reference, result.final_map(),
                                                         p.functional_map_size);
  result.candidates.push_back({"given map", result.final_map(), result.quality});
  return result;
}

/// \ingroup PkgTopologicalSignatures3Matching
/// Computes a point-to-point map from `source` to `target` with functional maps
/// (Ovsjanikov et al. 2012) whose probe functions are the heat and wave kernel
/// signatures and the topological signature of the vertices: both meshes are
/// scaled to unit area, the functional map of the probes is estimated, turned
/// into a point-to-point map and refined by spectral ICP and ZoomOut (Melzi et
/// al. 2019), for several candidate settings, among which one map is chosen by
/// its quality without ground truth (see `match_prepared_shapes()`).
/// `prepare_matching_shape()` then `match_prepared_shapes()` do the same in two
/// stages, and give the candidates and their quality.
///
/// \tparam ConcurrencyTag `CGAL::Sequential_tag` (default), or `CGAL::Parallel_tag`
///         (needs TBB) for the signatures and the nearest-neighbour searches on
///         all cores; the result does not depend on it.
/// \tparam TriangleMesh a model of `FaceListGraph` whose faces are triangles.
/// \tparam VertexImageMap a model of `WritablePropertyMap` with
///         `boost::graph_traits<TriangleMesh>::%vertex_descriptor` as key type (a
///         vertex of `source`) and as value type (a vertex of `target`).
/// \tparam NamedParameters1, NamedParameters2 sequences of named parameters.
///
/// \param source, target the meshes.
/// \param images receives, for each vertex of `source`, its image on `target`.
/// \param np1 an optional sequence of named parameters among the ones listed
///        below: the parameters of the matching, and the maps of `source`.
/// \param np2 an optional sequence of named parameters among `vertex_point_map`
///        and `vertex_index_map`: those of `target`.
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{basis_size}
///     \cgalParamDescription{the number of Laplace-Beltrami eigenpairs computed per shape; ZoomOut ends at this size}
///     \cgalParamType{an integer}
///     \cgalParamDefault{120}
///     \cgalParamExtra{at least 2, and below the number of vertices of each mesh (on a non-degenerate triangle)}
///   \cgalParamNEnd
///   \cgalParamNBegin{hks_times}
///     \cgalParamDescription{the number of times of the heat kernel signature, log-spaced (see `heat_kernel_signatures()`)}
///     \cgalParamType{a positive integer}
///     \cgalParamDefault{100}
///   \cgalParamNEnd
///   \cgalParamNBegin{wks_energies}
///     \cgalParamDescription{the number of energies of the wave kernel signature (see `wave_kernel_signatures()`)}
///     \cgalParamType{a positive integer}
///     \cgalParamDefault{100}
///   \cgalParamNEnd
///   \cgalParamNBegin{descriptor_stride}
///     \cgalParamDescription{every `descriptor_stride`-th HKS and WKS column is a probe function}
///     \cgalParamType{a positive integer}
///     \cgalParamDefault{4}
///   \cgalParamNEnd
///   \cgalParamNBegin{use_signature}
///     \cgalParamDescription{whether the components of the topological signature of the vertices
///                           (`compute_vertex_signatures()` on the unit-area mesh, Dijkstra backend) are probe functions}
///     \cgalParamType{Boolean}
///     \cgalParamDefault{`true`}
///   \cgalParamNEnd
///   \cgalParamNBegin{signature_dimension}
///     \cgalParamDescription{the number of components of the signature, each a probe function}
///     \cgalParamType{a positive integer}
///     \cgalParamDefault{10}
///   \cgalParamNEnd
///   \cgalParamNBegin{signature_weight}
///     \cgalParamDescription{the weight of each signature probe (each probe has `M`-norm 1 before it)}
///     \cgalParamType{`double`}
///     \cgalParamDefault{1}
///     \cgalParamExtra{finite and non-negative}
///   \cgalParamNEnd
///   \cgalParamNBegin{probe_weights}
///     \cgalParamDescription{one multiplier per probe function, HKS then WKS then signature columns
///                           (as `probe_function_counts()` counts them and `learn_probe_weights()` returns them),
///                           on top of `signature_weight`}
///     \cgalParamType{a range of `double`, e.g. `std::vector<double>` (copied; `std::cref()` avoids the copy)}
///     \cgalParamDefault{empty: all 1}
///     \cgalParamExtra{one finite positive weight per probe function}
///   \cgalParamNEnd
///   \cgalParamNBegin{functional_map_size}
///     \cgalParamDescription{the size `k` of the estimated functional map}
///     \cgalParamType{an integer}
///     \cgalParamDefault{30, or `basis_size` if smaller}
///     \cgalParamExtra{from 2 to `basis_size`}
///   \cgalParamNEnd
///   \cgalParamNBegin{commutativity_weight}
///     \cgalParamDescription{the weight `alpha` of the commutativity with the Laplacians, on eigenvalues divided by
///                           the `k`-th of the source (see `estimate_functional_map()`)}
///     \cgalParamType{`double`}
///     \cgalParamDefault{1}
///     \cgalParamExtra{finite and non-negative}
///   \cgalParamNEnd
///   \cgalParamNBegin{descriptor_commutativity_weight}
///     \cgalParamDescription{the weight `beta` of the commutativity with the multiplication operators of the probes;
///                           0 leaves that term out}
///     \cgalParamType{`double`}
///     \cgalParamDefault{0.1}
///     \cgalParamExtra{finite and non-negative}
///   \cgalParamNEnd
///   \cgalParamNBegin{operator_stride}
///     \cgalParamDescription{every `operator_stride`-th probe function gives a multiplication operator}
///     \cgalParamType{a positive integer}
///     \cgalParamDefault{2}
///   \cgalParamNEnd
///   \cgalParamNBegin{icp_iterations}
///     \cgalParamDescription{the number of spectral ICP iterations on the estimated map, before ZoomOut}
///     \cgalParamType{a non-negative integer}
///     \cgalParamDefault{0}
///   \cgalParamNEnd
///   \cgalParamNBegin{use_zoomout}
///     \cgalParamDescription{whether the map is refined by ZoomOut}
///     \cgalParamType{Boolean}
///     \cgalParamDefault{`true`}
///   \cgalParamNEnd
///   \cgalParamNBegin{zoomout_start}
///     \cgalParamDescription{ZoomOut starts from this top-left block of the estimated functional map}
///     \cgalParamType{a positive integer}
///     \cgalParamDefault{20}
///     \cgalParamExtra{the smaller of it and `functional_map_size` is used}
///   \cgalParamNEnd
///   \cgalParamNBegin{zoomout_step}
///     \cgalParamDescription{the growth of the functional map at each ZoomOut step}
///     \cgalParamType{a positive integer}
///     \cgalParamDefault{5}
///   \cgalParamNEnd
///   \cgalParamNBegin{compare_candidates}
///     \cgalParamDescription{whether several candidate maps are computed and one chosen by its quality (see
///                           `match_prepared_shapes()`); `false`: the one map of the parameters as given}
///     \cgalParamType{Boolean}
///     \cgalParamDefault{`true`}
///   \cgalParamNEnd
///   \cgalParamNBegin{candidate_basis_size}
///     \cgalParamDescription{with `compare_candidates` and ZoomOut: the candidates' ZoomOut stops at this many
///                           functions, they are compared there, and only the chosen one's goes on to `basis_size`
///                           (about half the time, a slightly less accurate choice: see matching.md); 0: every
///                           candidate is refined to `basis_size`}
///     \cgalParamType{an integer}
///     \cgalParamDefault{0}
///     \cgalParamExtra{0, or between the ZoomOut start and `basis_size`}
///   \cgalParamNEnd
///   \cgalParamNBegin{quality_samples}
///     \cgalParamDescription{the number of sampled source vertices of the geodesic distortion (see `map_quality()`)}
///     \cgalParamType{an integer}
///     \cgalParamDefault{100}
///     \cgalParamExtra{at least 2}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{a property map associating points to the vertices of the mesh}
///     \cgalParamType{a class model of `ReadablePropertyMap` with `boost::graph_traits<TriangleMesh>::%vertex_descriptor`
///                    as key type and `%Point_3` as value type}
///     \cgalParamDefault{`boost::get(CGAL::vertex_point, mesh)`}
///     \cgalParamExtra{If this parameter is omitted, an internal property map for `CGAL::vertex_point_t`
///                     must be available in `TriangleMesh`.}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_index_map}
///     \cgalParamDescription{a property map associating to each vertex of the mesh a unique index between `0` and
///                           `num_vertices(mesh) - 1`}
///     \cgalParamType{a class model of `ReadablePropertyMap` with `boost::graph_traits<TriangleMesh>::%vertex_descriptor`
///                    as key type and `std::size_t` as value type}
///     \cgalParamDefault{an automatically indexed internal map}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// \throws std::invalid_argument for a bad named parameter (naming it), before
///         any computation; for a face that is not a triangle, a basis size not
///         below the number of vertices, or a vertex index map that does not
///         number the vertices from 0 without gaps.
/// \throws std::overflow_error when the estimated functional map is not finite.
/// \throws std::runtime_error when the eigensolver does not converge.
template <typename ConcurrencyTag = CGAL::Sequential_tag, typename TriangleMesh, typename VertexImageMap,
          typename NamedParameters1 = parameters::Default_named_parameters,
          typename NamedParameters2 = parameters::Default_named_parameters>
void match_shapes(const TriangleMesh& source, const TriangleMesh& target, VertexImageMap images,
                  const NamedParameters1& np1 = parameters::default_values(),
                  const NamedParameters2& np2 = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  const internal::Matching_parameters p = internal::matching_parameters(np1);
  const auto source_vpm = choose_parameter(get_parameter(np1, ::CGAL::internal_np::vertex_point),
                                           get_const_property_map(vertex_point, source));
  const auto target_vpm = choose_parameter(get_parameter(np2, ::CGAL::internal_np::vertex_point),
                                           get_const_property_map(vertex_point, target));
  const auto source_vim = CGAL::get_initialized_vertex_index_map(source, np1);
  const auto target_vim = CGAL::get_initialized_vertex_index_map(target, np2);
  const auto source_vertices = internal::vertices_by_index(source, source_vim);
  const auto target_vertices = internal::vertices_by_index(target, target_vim);
  const Matching_shape s = internal::prepare_matching_shape<ConcurrencyTag>(source, p, source_vpm, source_vim);
  const Matching_shape t = internal::prepare_matching_shape<ConcurrencyTag>(target, p, target_vpm, target_vim);
  const Point_to_point_map map = internal::match_prepared_shapes<ConcurrencyTag>(s, t, p).final_map();
  for (std::size_t i = 0; i < map.size(); ++i) put(images, source_vertices[i], target_vertices[map[i]]);
}

} // namespace Topological_signatures_3
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIGNATURES_3_SHAPE_MATCHING_MATCH_SHAPES_H
