// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef TOPOSIG_FACE_FEATURES_H
#define TOPOSIG_FACE_FEATURES_H

// The per-face features of `toposig train`, `label` and `features`: the
// classical descriptors and the topological signatures (global, or local to
// geodesic balls) of each face, cached per mesh in a folder (the signatures
// of every vertex cost seconds to minutes; the cache makes a second run over
// the same mesh immediate).

#include "Mesh_io.h"

#include <cstddef>
#include <limits>
#include <string>
#include <vector>

namespace toposig {

/// The vertex signatures computed for the faces: no log scaling, the
/// eccentricity first, then this many pair terms; the face features keep
/// the first `signature_dim` of those terms.
constexpr std::size_t cached_signature_terms = 20;

struct Feature_options
{
  bool with_signature = true;      // the topological signature of the face
  bool with_classical = true;      // SDF, curvatures, PCA, average geodesic distance
  bool with_hks = true;            // the heat kernel signature at hks_times times (face: mean of its vertices)
  std::size_t signature_dim = 10;  // pair terms of the signature kept (eccentricity added)
  bool signature_quantiles = true; // each signature column as its area quantile on the mesh (else raw values)
  // The signatures kept, in order: +infinity for the global one (eccentricity
  // and pair terms), a finite r > 0 for the local one of the geodesic balls of
  // radius r times the mesh's mean eccentricity (pair terms only).
  std::vector<double> signature_radii{std::numeric_limits<double>::infinity()};
  int threads = 0;                 // 0: all cores
  std::string cache_dir;           // "" : no cache
  bool quiet = false;
};

/// Heat kernel signature of the face features: times, and eigenpairs of the
/// Laplace-Beltrami operator of the mesh scaled to unit area (fewer on a mesh
/// of at most that many vertices: all but one).
constexpr int hks_times = 8;
constexpr std::size_t hks_basis_size = 100;

/// The heat kernel signature of each face (row-major, `hks_times` per face):
/// the mean of its vertices' on the mesh scaled to unit area (`area`: the
/// mesh's).  In its own translation unit: the eigensolver's headers are heavy.
/// Throws `Usage_error` naming `path` on a degenerate mesh.
std::vector<double> face_heat_kernel_signatures(const Mesh& mesh, const std::string& path, double area);

/// The column names, in order: the classical features, `hks_0` ...
/// `hks_<hks_times-1>` with `with_hks`, then for each signature radius:
/// `sig_ecc`, `sig_0` ... `sig_<D-1>` for the global signature, `sig@r_0` ...
/// `sig@r_<D-1>` for the local one of radius r (with `signature_quantiles`,
/// each name followed by `_q`).
std::vector<std::string> face_feature_names(const Feature_options& options);

struct Face_features
{
  std::vector<double> values; // row-major, one row per face (file order)
  std::size_t columns = 0;
  std::vector<double> face_areas;
  std::vector<std::pair<std::size_t, std::size_t> > adjacency; // faces sharing an edge
  std::vector<double> adjacency_weights;                        // the CRF's Potts weights
};

/// The features of every face of `mesh` (read from `path`), from the cache
/// when there.  `vertex_signature_file`: an NPY of the (global) vertex
/// signatures computed earlier (`toposig signatures MESH --dim 21 --ecc
/// --no-log`), checked and used instead of computing them; the local ones, if
/// any, are computed (or read from the cache) with the radii those give.
/// Throws `Usage_error` for a mesh that is not made of triangles.
Face_features compute_face_features(const Mesh& mesh, const std::string& path, const Feature_options& options,
                                    const std::string& vertex_signature_file = "");

} // namespace toposig

#endif // TOPOSIG_FACE_FEATURES_H
