// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef TOPOSIG_MATCHING_FILES_H
#define TOPOSIG_MATCHING_FILES_H

// The files of shape matching: ground-truth correspondences (TOSCA's .vts), the
// prepared shapes in the shape cache, and the probe weights of `toposig learn-weights`.

#include "Mesh_io.h"
#include "Shape_cache.h"

#include <CGAL/Topological_signatures_3/Shape_matching/match_shapes.h>

#include <string>
#include <vector>

namespace toposig {

/// One 1-based vertex id per line (TOSCA's .vts), as 0-based indices < `limit`.
std::vector<std::size_t> read_vts(const std::string& path, std::size_t limit);

/// A mesh with vertices and edges whose faces are all triangles.
Mesh read_triangle_mesh(const std::string& path);

/// The key of a prepared shape's entries in the shape cache: the parameters
/// that its basis, descriptors and signatures depend on.
std::string matching_cache_key(int basis_size, int hks_times, int wks_energies, int signature_dimension);

/// Reads a prepared shape of `vertices` vertices from `cache`; false (a miss,
/// recomputed) for missing, damaged or foreign entries, or without the
/// signatures when `need_signature`.
bool load_matching_shape(const Shape_cache& cache, const std::string& key,
                         CGAL::Topological_signatures_3::Matching_shape& shape, bool need_signature,
                         std::size_t vertices);

/// Writes a prepared shape into `cache`.
void store_matching_shape(const Shape_cache& cache, const std::string& key,
                          const CGAL::Topological_signatures_3::Matching_shape& shape);

/// The weights file of learn-weights: a header naming the probe functions
/// (`layout`, e.g. "hks 25 wks 25 signature 10"), then one weight a line.
void write_probe_weights(const std::string& path, const std::string& layout, const std::vector<double>& w);

/// Reads a weights file for the probe functions `expected` (a layout), `count` of them.
std::vector<double> read_probe_weights(const std::string& path, const std::string& expected, std::size_t count);

} // namespace toposig

#endif // TOPOSIG_MATCHING_FILES_H
