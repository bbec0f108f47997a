// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_TOPOLOGICAL_SIGNATURES_3_SEGMENTATION_FACE_FEATURE_OPTIONS_H
#define CGAL_TOPOLOGICAL_SIGNATURES_3_SEGMENTATION_FACE_FEATURE_OPTIONS_H

/// \file Face_feature_options.h
/// What the per-face features of supervised labeling are made of, their
/// column names and the versions of their definitions: light, so that a
/// model can be read and checked without the features' heavy headers.

#include <CGAL/Topological_signatures_3/parameters.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {
namespace Topological_signatures_3 {

/// \ingroup PkgTopologicalSignatures3Segmentation
/// The vertex signatures behind the face signatures: no log scaling, the
/// eccentricity first, then this many pair terms, of which the face features
/// keep the first `Face_feature_options::signature_dimension`.
constexpr std::size_t face_signature_terms = 20;

/// \ingroup PkgTopologicalSignatures3Segmentation
/// The heat kernel signature of the features: this many times, from the
/// eigenpairs of the Laplace-Beltrami operator of the mesh scaled to unit area
/// (`face_hks_basis_size`, or all but one on a mesh of fewer vertices).
constexpr int face_hks_times = 8;
constexpr std::size_t face_hks_basis_size = 100;

/// \ingroup PkgTopologicalSignatures3Segmentation
/// At most this many signature radii, each finite one at most
/// `max_signature_radius`: a ball of radius 2 already holds the whole mesh
/// (every eccentricity is at most twice the smallest), so larger ones only
/// repeat the global pair terms.
constexpr std::size_t max_signature_radii = 8;
constexpr double max_signature_radius = 1000;

/// \ingroup PkgTopologicalSignatures3Segmentation
/// The versions of the definitions of the features: a cache keys its entries
/// by them and a model records those of its features, so that neither serves
/// features computed otherwise.  Each changes when its feature's definition does.
constexpr const char* classical_features_version = "classical-v2";
constexpr const char* vertex_signatures_version = "vertex-signatures-v1:dijkstra:ecc:nolog:21";
constexpr const char* heat_kernel_signature_version = "hks-v2:unit-area:k100:t8";

/// \ingroup PkgTopologicalSignatures3Segmentation
/// The per-face features of `compute_face_features()`, in column order: the
/// classical descriptors, the heat kernel signature, then one topological
/// signature per entry of `signature_radii`.
struct Face_feature_options
{
  bool with_classical = true;      ///< shape diameter function, curvatures, PCA, average geodesic distance
  bool with_hks = true;            ///< the heat kernel signature (a face: the mean of its vertices')
  bool with_signature = true;      ///< the topological signatures
  std::size_t signature_dimension = 10; ///< pair terms kept per signature, at most `face_signature_terms`
  bool signature_quantiles = true; ///< each signature column replaced by its area quantile on the mesh
  /// The signatures kept: `+infinity` for the global one (eccentricity and
  /// pair terms), a finite `r > 0` for the local one of the geodesic balls of
  /// radius `r` times the mesh's mean eccentricity (pair terms only).
  std::vector<double> signature_radii{std::numeric_limits<double>::infinity()};
};

/// \ingroup PkgTopologicalSignatures3Segmentation
/// A signature radius as the feature names and the model files spell it:
/// `global` for infinity, else the shortest decimal that reads back the same.
inline std::string signature_radius_text(double radius)
{
  if (std::isinf(radius)) return "global";
  // strtod, not stod: a rounding past the largest double reads as infinity instead of throwing.
  std::string best;
  for (int digits = 1; digits <= 17; ++digits) {
    std::ostringstream text;
    text.precision(digits);
    text << radius;
    const std::string t = text.str();
    if (std::strtod(t.c_str(), nullptr) == radius && (best.empty() || t.size() < best.size())) best = t;
  }
  return best;
}

/// \ingroup PkgTopologicalSignatures3Segmentation
/// Reads signature radii: `global` or numbers in `(0, max_signature_radius]`
/// separated by commas, each once, at most `max_signature_radii` of them.
/// Throws `std::invalid_argument` naming `source` otherwise.
inline std::vector<double> parse_signature_radii(const std::string& text, const std::string& source)
{
  const std::string what = source + " (global, or ball radii in (0, " + signature_radius_text(max_signature_radius) +
                           "] relative to the mesh's mean eccentricity, separated by commas)";
  std::vector<double> radii;
  for (std::size_t start = 0, comma = 0; comma != std::string::npos; start = comma + 1) {
    comma = text.find(',', start);
    const std::string item = text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    if (item.empty()) throw std::invalid_argument(what + ": an empty item in \"" + text + "\"");
    double r = std::numeric_limits<double>::infinity();
    if (item != "global") {
      // strtod skips leading blanks, which the item may not have.
      char* end = nullptr;
      r = std::isspace(static_cast<unsigned char>(item.front())) ? 0. : std::strtod(item.c_str(), &end);
      if (end != item.c_str() + item.size() || !(r > 0) || !(r <= max_signature_radius))
        throw std::invalid_argument(what + ": \"" + item + "\" is not global nor a number in that range");
    }
    if (std::find(radii.begin(), radii.end(), r) != radii.end())
      throw std::invalid_argument(what + ": " + signature_radius_text(r) + " is given twice");
    radii.push_back(r);
  }
  if (radii.size() > max_signature_radii)
    throw std::invalid_argument(what + ": at most " + std::to_string(max_signature_radii) + " radii");
  return radii;
}

/// \ingroup PkgTopologicalSignatures3Segmentation
/// The scales of the classical features, as fractions of `sqrt(area)`.
struct Classical_face_feature_options
{
  std::vector<double> curvature_radii{0.01, 0.02, 0.05, 0.1}; ///< jet fitting neighbourhoods
  std::vector<double> pca_radii{0.02, 0.05, 0.1, 0.2, 0.4};   ///< PCA neighbourhoods
  std::size_t sdf_rays = 25;                                  ///< rays of `CGAL::sdf_values()`
  std::size_t geodesic_sources = 32;                          ///< sources of the average geodesic distance
};

/// \ingroup PkgTopologicalSignatures3Segmentation
/// The names of the columns of `classical_face_features()`, in order.
inline std::vector<std::string> classical_face_feature_names(const Classical_face_feature_options& o)
{
  std::vector<std::string> names{"sdf", "sdf_normalized"};
  for (double r : o.curvature_radii)
    for (const char* n : {"k1", "k2", "mean_curvature", "gaussian_curvature"})
      names.push_back(std::string(n) + "@" + std::to_string(r).substr(0, 5));
  for (double r : o.pca_radii)
    for (const char* n : {"pca_l2/l1", "pca_l3/l1", "pca_l3/sum"})
      names.push_back(std::string(n) + "@" + std::to_string(r).substr(0, 5));
  names.push_back("agd");
  names.push_back("agd/min");
  return names;
}

/// \ingroup PkgTopologicalSignatures3Segmentation
/// The column names, in order: the classical features, `hks_0` ...
/// `hks_7`, then for each signature radius `sig_ecc`, `sig_0` ... `sig_<D-1>`
/// for the global signature, `sig@r_0` ... `sig@r_<D-1>` for the local one of
/// radius r (each followed by `_q` with `signature_quantiles`).
inline std::vector<std::string> face_feature_names(const Face_feature_options& options)
{
  std::vector<std::string> names;
  if (options.with_classical) names = classical_face_feature_names(Classical_face_feature_options());
  if (options.with_hks)
    for (int i = 0; i < face_hks_times; ++i) names.push_back("hks_" + std::to_string(i));
  if (options.with_signature) {
    const std::string suffix = options.signature_quantiles ? "_q" : "";
    for (double radius : options.signature_radii) {
      const std::string prefix = std::isinf(radius) ? "sig_" : "sig@" + signature_radius_text(radius) + "_";
      if (std::isinf(radius)) names.push_back(prefix + "ecc" + suffix);
      for (std::size_t i = 0; i < options.signature_dimension; ++i)
        names.push_back(prefix + std::to_string(i) + suffix);
    }
  }
  return names;
}

/// \ingroup PkgTopologicalSignatures3Segmentation
/// The versions of the features that `options` asks for, comma-separated
/// (`none` for none).
inline std::string face_feature_definitions(const Face_feature_options& options)
{
  std::string s;
  auto add = [&](const char* version) { s += (s.empty() ? "" : ",") + std::string(version); };
  if (options.with_classical) add(classical_features_version);
  if (options.with_signature) add(vertex_signatures_version);
  if (options.with_hks) add(heat_kernel_signature_version);
  return s.empty() ? "none" : s;
}

/// \ingroup PkgTopologicalSignatures3Segmentation
/// Throws `std::invalid_argument` on options that `compute_face_features()`
/// cannot honour: no feature at all, a signature dimension of 0 or above
/// `face_signature_terms`, no signature radius or a radius out of range.
inline void check_face_feature_options(const Face_feature_options& options)
{
  if (!options.with_classical && !options.with_hks && !options.with_signature)
    throw std::invalid_argument("face features: none asked for");
  if (!options.with_signature) return;
  if (options.signature_dimension < 1 || options.signature_dimension > face_signature_terms)
    throw std::invalid_argument("face features: the signature dimension must be between 1 and " +
                                std::to_string(face_signature_terms));
  if (options.signature_radii.empty() || options.signature_radii.size() > max_signature_radii)
    throw std::invalid_argument("face features: between 1 and " + std::to_string(max_signature_radii) +
                                " signature radii");
  for (double r : options.signature_radii)
    if (!(std::isinf(r) && r > 0) && !(r > 0 && r <= max_signature_radius))
      throw std::invalid_argument("face features: a signature radius of " + signature_radius_text(r) +
                                  " (+infinity, or in (0, 1000])");
}

/// \ingroup PkgTopologicalSignatures3Segmentation
/// The options given by named parameters, checked by `check_face_feature_options()`.
///
/// \tparam NamedParameters a sequence of named parameters.
///
/// \param np a sequence of named parameters among the ones listed below; the
///        others are ignored.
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
/// \cgalNamedParamsEnd
///
/// \throws std::invalid_argument on options out of range.
template <typename NamedParameters>
Face_feature_options face_feature_options(const NamedParameters& np)
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  Face_feature_options o;
  o.with_classical = choose_parameter(get_parameter(np, internal_np::use_classical_features), o.with_classical);
  o.with_hks = choose_parameter(get_parameter(np, internal_np::use_heat_kernel_signature), o.with_hks);
  o.with_signature = choose_parameter(get_parameter(np, internal_np::use_signature), o.with_signature);
  o.signature_dimension = static_cast<std::size_t>(
      choose_parameter(get_parameter(np, internal_np::signature_dimension), o.signature_dimension));
  o.signature_quantiles = choose_parameter(get_parameter(np, internal_np::use_signature_quantiles), o.signature_quantiles);
  o.signature_radii = choose_parameter(get_parameter(np, internal_np::signature_radii), o.signature_radii);
  check_face_feature_options(o);
  return o;
}

} // namespace Topological_signatures_3
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIGNATURES_3_SEGMENTATION_FACE_FEATURE_OPTIONS_H
