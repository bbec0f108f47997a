// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef TOPOSIG_MATCHING_FILES_H
#define TOPOSIG_MATCHING_FILES_H

// The files of shape matching: ground-truth correspondences (TOSCA's .vts), the
// per-shape cache of bases and descriptors, and the probe weights of
// `toposig learn-weights`.

#include "Mesh_io.h"

#include <CGAL/Topological_signatures_3/Shape_matching/match_shapes.h>

#include <cstdint>
#include <string>
#include <vector>

namespace toposig {

/// One 1-based vertex id per line (TOSCA's .vts), as 0-based indices < `limit`.
std::vector<std::size_t> read_vts(const std::string& path, std::size_t limit);

/// A mesh with vertices and edges whose faces are all triangles.
Mesh read_triangle_mesh(const std::string& path);

/// The whole of a file, for the key of its cache entry.
std::string file_contents(const std::string& path);

/// The cache file of a shape: named after the mesh file and the parameters that
/// the stored basis and descriptors depend on, and the key of the mesh file's contents.
std::string matching_cache_path(const std::string& dir, const std::string& mesh_path, int basis_size, int hks_times,
                                int wks_energies, int signature_dimension, std::uint64_t key);

/// Reads a cached shape of `vertices` vertices; false (a miss, recomputed) for
/// a missing, damaged or foreign file, or one without the signatures when
/// `need_signature`.
bool load_matching_shape(const std::string& path, std::uint64_t key,
                         CGAL::Topological_signatures_3::Matching_shape& shape, bool need_signature,
                         std::size_t vertices);

/// Writes a shape into the cache (temporary name, then renamed).
void store_matching_shape(const std::string& path, std::uint64_t key,
                          const CGAL::Topological_signatures_3::Matching_shape& shape);

/// The weights file of learn-weights: a header naming the probe functions
/// (`layout`, e.g. "hks 25 wks 25 signature 10"), then one weight a line.
void write_probe_weights(const std::string& path, const std::string& layout, const std::vector<double>& w);

/// Reads a weights file for the probe functions `expected` (a layout), `count` of them.
std::vector<double> read_probe_weights(const std::string& path, const std::string& expected, std::size_t count);

} // namespace toposig

#endif // TOPOSIG_MATCHING_FILES_H
