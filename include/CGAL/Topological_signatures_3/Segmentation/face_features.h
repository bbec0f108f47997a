// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_TOPOLOGICAL_SIGNATURES_3_SEGMENTATION_FACE_FEATURES_H
#define CGAL_TOPOLOGICAL_SIGNATURES_3_SEGMENTATION_FACE_FEATURES_H

/// \file face_features.h
/// The per-face features of supervised labeling (the paper's Section 5.2):
/// classical descriptors, the heat kernel signature and topological
/// signatures, global or local to geodesic balls, one row per face.

#include <CGAL/Topological_signatures_3/Segmentation/Face_feature_options.h>
#include <CGAL/Topological_signatures_3/Segmentation/classical_face_features.h>
#include <CGAL/Topological_signatures_3/Segmentation/crf_face_labeling.h>
#include <CGAL/Topological_signatures_3/Segmentation/face_area_quantiles.h>
#include <CGAL/Topological_signatures_3/Segmentation/face_signatures.h>
#include <CGAL/Topological_signatures_3/Segmentation/internal/vertex_mean_on_face.h>
#include <CGAL/Topological_signatures_3/Shape_matching/Laplace_beltrami_basis.h>
#include <CGAL/Topological_signatures_3/Shape_matching/internal/Scaled_point_map.h>
#include <CGAL/Topological_signatures_3/Shape_matching/spectral_descriptors.h>
#include <CGAL/Topological_signatures_3/compute_vertex_signatures.h>
#include <CGAL/Topological_signatures_3/parameters.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/tags.h>

#include <boost/property_map/property_map.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <functional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Topological_signatures_3 {

/// \ingroup PkgTopologicalSignatures3Segmentation
/// The default `FaceFeatureCache`: nothing is kept.
///
/// A model of the concept `FaceFeatureCache` keeps the costly parts of the
/// features of one mesh between runs (the vertex signatures take seconds to
/// minutes); it has
/// - `bool find(const std::string& key, std::size_t rows, std::size_t columns, std::vector<double>& values)`:
///   fills `values` (row-major) and returns `true` when it holds an entry of
///   that key and shape, all finite;
/// - `void store(const std::string& key, std::size_t rows, std::size_t columns, const std::vector<double>& values)`.
///
/// The keys name the definitions of the parts (`Face_feature_options.h`):
/// `classical_features_version + ".classical"` (faces x classical columns),
/// `heat_kernel_signature_version + ".hks"` (faces x `face_hks_times`),
/// `vertex_signatures_version + ".vsig"` (vertices x `1 + face_signature_terms`:
/// the eccentricity, then the pair terms of the raw distances), and for a
/// local radius `r` of a mesh whose mean eccentricity is `e`,
/// `"local-" + vertex_signatures_version + ":r=" + signature_radius_text(r) + ":R=" + r*e + ".lsig"`
/// (`r*e` with 17 digits; the same layout, the first column the clipped eccentricity).
struct No_face_feature_cache
{
  bool find(const std::string&, std::size_t, std::size_t, std::vector<double>&) { return false; }
  void store(const std::string&, std::size_t, std::size_t, const std::vector<double>&) {}
};

namespace internal {

// The vertex signatures behind the face signatures: raw distances, the
// eccentricity first, then the pair terms.
inline auto face_signature_vector_parameters()
{
  return parameters::signature_dimension(1 + face_signature_terms).use_log_scaling(false).add_eccentricity_term(true);
}

// The heat kernel signature of each face (row-major): the mean of its
// vertices' on the mesh scaled to unit area (`area`: the mesh's), so that it
// does not depend on the scale (its times are set by the spectrum, as in the
// matching module).
template <typename TriangleMesh>
std::vector<double> face_heat_kernel_signatures(const TriangleMesh& tm, double area)
{
  const auto vim = CGAL::get_initialized_vertex_index_map(tm);
  const auto fim = CGAL::get_initialized_face_index_map(tm);
  const Scaled_point_map<typename boost::property_map<TriangleMesh, vertex_point_t>::const_type> scaled(
      get(CGAL::vertex_point, tm), 1 / std::sqrt(area));
  Eigen::MatrixXd hks;
  try {
    const Laplace_beltrami_operator op =
        cotangent_laplacian(tm, parameters::vertex_point_map(scaled).vertex_index_map(vim));
    // The basis is at most the vertices with mass, less one.
    const std::size_t with_mass = static_cast<std::size_t>(num_vertices(tm)) - op.massless_vertices.size();
    const Laplace_beltrami_basis basis =
        laplace_beltrami_basis(op, (std::min)(face_hks_basis_size, with_mass > 0 ? with_mass - 1 : 0));
    hks = heat_kernel_signatures(basis, face_hks_times);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("no heat kernel signature (") + e.what() + "): a degenerate mesh?");
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(std::string("no heat kernel signature (") + e.what() + ")");
  }
  const std::size_t columns = static_cast<std::size_t>(face_hks_times);
  std::vector<double> result(static_cast<std::size_t>(num_faces(tm)) * columns, 0.);
  for (auto f : faces(tm))
    vertex_mean_on_face(
        tm, f, columns, [&](auto v) { return hks.row(static_cast<Eigen::Index>(get(vim, v))); },
        &result[static_cast<std::size_t>(get(fim, f)) * columns]);
  return result;
}

// The vertex signatures of the geodesic balls of each finite radius of
// `options` (r times `scale`, the mean eccentricity), laid out as the global
// ones (empty for the global radius), from `cache` when there; the radii
// missing from it are computed from `kept` diagrams when given, else in one
// pass over the diagrams.
template <typename ConcurrencyTag, typename TriangleMesh, typename Cache>
std::vector<std::vector<double> > local_vertex_signatures(
    const TriangleMesh& tm, const Face_feature_options& options, double scale,
    const std::vector<std::vector<std::pair<double, double> > >* kept, Cache& cache, int threads)
{
  const std::size_t nv = static_cast<std::size_t>(num_vertices(tm)), terms = 1 + face_signature_terms;
  const std::vector<double>& radii = options.signature_radii;
  std::vector<std::vector<double> > result(radii.size());
  std::vector<std::string> keys(radii.size());
  std::vector<std::size_t> missing;
  for (std::size_t k = 0; k < radii.size(); ++k) {
    if (std::isinf(radii[k])) continue;
    std::ostringstream key;
    key.precision(17);
    key << "local-" << vertex_signatures_version << ":r=" << signature_radius_text(radii[k])
        << ":R=" << radii[k] * scale << ".lsig";
    keys[k] = key.str();
    if (!cache.find(keys[k], nv, terms, result[k])) missing.push_back(k);
  }
  if (missing.empty()) return result;
  for (std::size_t k : missing) result[k].assign(nv * terms, 0.);
  const auto fill = [&](std::size_t i, const auto& diagram) {
    for (std::size_t k : missing)
      signature_vector(diagram, result[k].begin() + i * terms,
                       face_signature_vector_parameters().ball_radius(radii[k] * scale));
  };
  const auto vim = CGAL::get_initialized_vertex_index_map(tm);
  if (kept) {
    for (std::size_t i = 0; i < nv; ++i) fill(i, (*kept)[i]);
  } else {
    visit_vertex_persistence_diagrams<ConcurrencyTag>(
        tm, [&](auto v, const Persistence_diagram& diagram) { fill(get(vim, v), diagram); },
        parameters::number_of_threads(threads).vertex_index_map(vim));
  }
  for (std::size_t k : missing) cache.store(keys[k], nv, terms, result[k]);
  return result;
}

} // namespace internal

/// \ingroup PkgTopologicalSignatures3Segmentation
/// Computes the per-face features of a triangle mesh (`face_feature_names(options)`
/// names the columns) and writes each face's row in `face_feature_map`:
/// - the classical descriptors of `classical_face_features()`;
/// - the heat kernel signature at `face_hks_times` times, from the first
///   `face_hks_basis_size` eigenpairs of the Laplace-Beltrami operator of the
///   mesh scaled to unit area (a face: the mean of its vertices');
/// - for each signature radius, the face signature (the mean of its vertices'
///   signature vectors, `face_signatures()`) of the raw geodesic distances
///   divided by the mean eccentricity of the vertices, so that a scaled copy
///   of the mesh has the same features: the eccentricity and
///   `signature_dimension` pair terms for the global signature, the pair terms
///   of the diagram of `min(f_x, R)` for a local one of radius `R = r * mean
///   eccentricity`; with `signature_quantiles`, each of these columns replaced
///   by its area quantile on the mesh (`face_area_quantiles()`), which makes
///   them comparable between shapes of one category.
///
/// Every value is finite and within single precision (the classifiers read floats).
///
/// \tparam ConcurrencyTag `CGAL::Sequential_tag` (the default) or
///         `CGAL::Parallel_tag` / `CGAL::Parallel_if_available_tag`, for the
///         vertex signatures (see `visit_vertex_persistence_diagrams()`).
/// \tparam TriangleMesh a model of `FaceListGraph` and `HalfedgeListGraph` whose faces are triangles.
/// \tparam FaceFeatureMap a `WritablePropertyMap` from faces to `std::vector<double>`.
/// \param tm the mesh (its internal vertex points).
/// \param face_feature_map receives the rows.
/// \param options what the features are made of.
/// \param np an optional sequence of named parameters among the ones listed below.
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{number_of_threads}
///     \cgalParamDescription{threads of the vertex signatures (with a parallel `ConcurrencyTag`), 0 for all cores}
///     \cgalParamType{int}
///     \cgalParamDefault{0}
///   \cgalParamNEnd
///   \cgalParamNBegin{feature_cache}
///     \cgalParamDescription{where the costly parts are looked up and kept, passed by `std::ref`}
///     \cgalParamType{a model of `FaceFeatureCache` (see `No_face_feature_cache`)}
///     \cgalParamDefault{`No_face_feature_cache`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// \returns the column names, `face_feature_names(options)`.
/// \throws std::invalid_argument on options out of range (`check_face_feature_options()`),
///         a mesh that is not made of triangles, has no area, whose vertices all
///         have eccentricity 0, on which the Laplace-Beltrami operator or a
///         classical feature is not defined, or a feature beyond single precision.
template <typename ConcurrencyTag = CGAL::Sequential_tag, typename TriangleMesh, typename FaceFeatureMap,
          typename NamedParameters = parameters::Default_named_parameters>
std::vector<std::string> compute_face_features(const TriangleMesh& tm, FaceFeatureMap face_feature_map,
                                               const Face_feature_options& options,
                                               const NamedParameters& np = parameters::default_values())
{
  check_face_feature_options(options);
  if (!CGAL::is_triangle_mesh(tm)) throw std::invalid_argument("the face features need a triangle mesh");
  No_face_feature_cache no_cache;
  auto& cache = parameters::choose_parameter(parameters::get_parameter_reference(np, internal_np::feature_cache),
                                             no_cache);
  const int threads = parameters::choose_parameter(parameters::get_parameter(np, internal_np::number_of_threads), 0);
  const std::vector<std::string> names = face_feature_names(options);
  const std::size_t nf = static_cast<std::size_t>(num_faces(tm)), nv = static_cast<std::size_t>(num_vertices(tm));
  const auto vim = CGAL::get_initialized_vertex_index_map(tm);
  const auto fim = CGAL::get_initialized_face_index_map(tm);

  const Face_adjacency adjacency = face_adjacency(tm);
  double area = 0;
  for (double a : adjacency.face_areas) area += a;
  if (!(area > 0) || !std::isfinite(area)) throw std::invalid_argument("the mesh has no area");

  std::vector<double> face_hks;
  const std::size_t hks_columns = options.with_hks ? static_cast<std::size_t>(face_hks_times) : 0;
  if (options.with_hks) {
    const std::string key = std::string(heat_kernel_signature_version) + ".hks";
    if (!cache.find(key, nf, hks_columns, face_hks)) {
      face_hks = internal::face_heat_kernel_signatures(tm, area);
      cache.store(key, nf, hks_columns, face_hks);
    }
  }

  std::vector<double> classical;
  std::size_t classical_columns = 0;
  if (options.with_classical) {
    const Classical_face_feature_options classical_options;
    classical_columns = classical_face_feature_names(classical_options).size();
    const std::string key = std::string(classical_features_version) + ".classical";
    if (!cache.find(key, nf, classical_columns, classical)) {
      classical = classical_face_features(tm, classical_options);
      cache.store(key, nf, classical_columns, classical);
    }
  }

  // One row per face: the columns of each signature radius in turn.
  std::vector<std::vector<double> > face_signature(nf);
  std::size_t signature_columns = 0;
  if (options.with_signature) {
    // The global signatures come first even when only local ones are kept:
    // their eccentricities give the mesh's scale, and so the balls' radii.
    const std::size_t terms = 1 + face_signature_terms;
    const std::string key = std::string(vertex_signatures_version) + ".vsig";
    std::vector<double> vertex_signatures;
    // The diagrams are kept when a local radius is asked for (whose cached
    // columns, keyed by R, cannot be looked up before the mean eccentricity):
    // 16 bytes a point, no second pass over the distances.
    std::vector<std::vector<std::pair<double, double> > > kept_diagrams;
    if (!cache.find(key, nv, terms, vertex_signatures)) {
      bool keep = false;
      for (double radius : options.signature_radii) keep = keep || !std::isinf(radius);
      if (keep) kept_diagrams.resize(nv);
      vertex_signatures.assign(nv * terms, 0.);
      visit_vertex_persistence_diagrams<ConcurrencyTag>(
          tm,
          [&](auto v, const Persistence_diagram& diagram) {
            const std::size_t i = get(vim, v);
            signature_vector(diagram, vertex_signatures.begin() + i * terms,
                             internal::face_signature_vector_parameters());
            if (keep)
              for (const Persistence_point& p : diagram) kept_diagrams[i].emplace_back(p.birth, p.death);
          },
          parameters::number_of_threads(threads).vertex_index_map(vim));
      cache.store(key, nv, terms, vertex_signatures);
    }
    // Raw distances divided by the mean eccentricity: without the log scaling
    // the vector is homogeneous of degree 1 in the distances, and an intrinsic
    // scale suits geodesic quantities better than sqrt(area).
    double scale = 0;
    for (std::size_t v = 0; v < nv; ++v) scale += vertex_signatures[v * terms] / double(nv);
    if (!(scale > 0)) throw std::invalid_argument("every vertex has eccentricity 0");
    const std::vector<std::vector<double> > local = internal::local_vertex_signatures<ConcurrencyTag>(
        tm, options, scale, kept_diagrams.empty() ? nullptr : &kept_diagrams, cache, threads);
    for (std::size_t k = 0; k < options.signature_radii.size(); ++k) {
      const bool global = std::isinf(options.signature_radii[k]);
      const std::vector<double>& values = global ? vertex_signatures : local[k];
      const std::size_t first = global ? 0 : 1, kept_terms = 1 + options.signature_dimension - first;
      std::vector<std::vector<double> > kept(nv), per_face(nf);
      for (std::size_t v = 0; v < nv; ++v)
        for (std::size_t c = first; c < first + kept_terms; ++c) kept[v].push_back(values[v * terms + c] / scale);
      const auto per_face_map = boost::make_iterator_property_map(per_face.begin(), fim);
      face_signatures(tm, boost::make_iterator_property_map(kept.begin(), vim), per_face_map);
      if (options.signature_quantiles) face_area_quantiles(tm, per_face_map);
      for (std::size_t f = 0; f < nf; ++f)
        face_signature[f].insert(face_signature[f].end(), per_face[f].begin(), per_face[f].end());
      signature_columns += kept_terms;
    }
  }

  const std::size_t columns = classical_columns + hks_columns + signature_columns;
  for (auto f : faces(tm)) {
    const std::size_t i = get(fim, f);
    std::vector<double> row(columns);
    for (std::size_t c = 0; c < classical_columns; ++c) row[c] = classical[i * classical_columns + c];
    for (std::size_t c = 0; c < hks_columns; ++c) row[classical_columns + c] = face_hks[i * hks_columns + c];
    for (std::size_t c = 0; c < signature_columns; ++c) row[classical_columns + hks_columns + c] = face_signature[i][c];
    // A value beyond single precision would be infinite for the classifiers.
    for (std::size_t c = 0; c < columns; ++c)
      if (!std::isfinite(static_cast<float>(row[c])))
        throw std::invalid_argument("the feature " + names[c] + " of face " + std::to_string(i) + " is " +
                                    (std::isfinite(row[c]) ? "beyond single precision" : "not finite") +
                                    " (degenerate mesh?)");
    put(face_feature_map, f, std::move(row));
  }
  return names;
}

/// \ingroup PkgTopologicalSignatures3Segmentation
/// The same with the options given as named parameters
/// (`face_feature_options(np)`).
///
/// \tparam ConcurrencyTag as for the other overload.
/// \tparam TriangleMesh a model of `FaceListGraph` and `HalfedgeListGraph` whose faces are triangles.
/// \tparam FaceFeatureMap a `WritablePropertyMap` from faces to `std::vector<double>`.
/// \tparam NamedParameters a sequence of named parameters.
///
/// \param tm the mesh (its internal vertex points).
/// \param face_feature_map receives the rows.
/// \param np an optional sequence of named parameters among the ones listed below.
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{use_classical_features}
///     \cgalParamDescription{whether the classical descriptors are features (`Face_feature_options::with_classical`)}
///     \cgalParamType{Boolean}
///     \cgalParamDefault{`true`}
///   \cgalParamNEnd
///   \cgalParamNBegin{use_heat_kernel_signature}
///     \cgalParamDescription{whether the heat kernel signature is a feature (`Face_feature_options::with_hks`)}
///     \cgalParamType{Boolean}
///     \cgalParamDefault{`true`}
///   \cgalParamNEnd
///   \cgalParamNBegin{use_signature}
///     \cgalParamDescription{whether the topological signatures are features (`Face_feature_options::with_signature`)}
///     \cgalParamType{Boolean}
///     \cgalParamDefault{`true`}
///     \cgalParamExtra{At least one of the three kinds of features must be asked for.}
///   \cgalParamNEnd
///   \cgalParamNBegin{signature_dimension}
///     \cgalParamDescription{the pair terms kept per signature (`Face_feature_options::signature_dimension`)}
///     \cgalParamType{an integer type, converted to `std::size_t`}
///     \cgalParamDefault{10}
///     \cgalParamExtra{from 1 to `face_signature_terms` (20), with `use_signature`}
///   \cgalParamNEnd
///   \cgalParamNBegin{use_signature_quantiles}
///     \cgalParamDescription{whether each signature column is replaced by its area quantile on the mesh
///                           (`Face_feature_options::signature_quantiles`)}
///     \cgalParamType{Boolean}
///     \cgalParamDefault{`true`}
///   \cgalParamNEnd
///   \cgalParamNBegin{signature_radii}
///     \cgalParamDescription{the signatures kept: `+infinity` for the global one, a finite `r` for the local one
///                           of the geodesic balls of radius `r` times the mesh's mean eccentricity
///                           (`Face_feature_options::signature_radii`)}
///     \cgalParamType{`std::vector<double>`}
///     \cgalParamDefault{`{+infinity}`: the global signature alone}
///     \cgalParamExtra{from 1 to `max_signature_radii` (8) radii, each `+infinity` or in
///                     `(0, max_signature_radius]` (1000), with `use_signature`}
///   \cgalParamNEnd
///   \cgalParamNBegin{number_of_threads}
///     \cgalParamDescription{threads of the vertex signatures (with a parallel `ConcurrencyTag`), 0 for all cores}
///     \cgalParamType{int}
///     \cgalParamDefault{0}
///   \cgalParamNEnd
///   \cgalParamNBegin{feature_cache}
///     \cgalParamDescription{where the costly parts are looked up and kept, passed by `std::ref`}
///     \cgalParamType{a model of `FaceFeatureCache` (see `No_face_feature_cache`)}
///     \cgalParamDefault{`No_face_feature_cache`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// \returns the column names, `face_feature_names(face_feature_options(np))`.
/// \throws std::invalid_argument as the other overload.
template <typename ConcurrencyTag = CGAL::Sequential_tag, typename TriangleMesh, typename FaceFeatureMap,
          typename NamedParameters = parameters::Default_named_parameters>
std::vector<std::string> compute_face_features(const TriangleMesh& tm, FaceFeatureMap face_feature_map,
                                               const NamedParameters& np = parameters::default_values())
{
  return compute_face_features<ConcurrencyTag>(tm, face_feature_map, face_feature_options(np), np);
}

} // namespace Topological_signatures_3
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIGNATURES_3_SEGMENTATION_FACE_FEATURES_H
