// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef TOPOSIG_FACE_FEATURE_FILES_H
#define TOPOSIG_FACE_FEATURE_FILES_H

// The per-face features of `toposig features`, `train` and `label`: the
// library's compute_face_features() with a cache of NPY files in a folder,
// one per mesh file and part, and timing lines on standard error.

#include "Mesh_io.h"

#include <CGAL/Topological_signatures_3/Segmentation/Face_feature_options.h>

#include <string>
#include <vector>

namespace toposig {

/// The features and how a run computes them.
struct Feature_run
{
  CGAL::Topological_signatures_3::Face_feature_options options;
  int threads = 0;       // 0: all cores
  std::string cache_dir; // "": no cache
  bool quiet = false;
};

/// The feature row of every face of `mesh` (read from `path`), in face order,
/// from the cache when there.  `vertex_signature_file`: an NPY of the global
/// vertex signatures computed earlier (`toposig signatures MESH --dim 21 --ecc
/// --no-log`), checked and used instead of computing them.  Errors name `path`.
std::vector<std::vector<double> > face_features_of(const Mesh& mesh, const std::string& path, const Feature_run& run,
                                                   const std::string& vertex_signature_file = "");

} // namespace toposig

#endif // TOPOSIG_FACE_FEATURE_FILES_H
