// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef TOPOSIG_SHAPE_CACHE_H
#define TOPOSIG_SHAPE_CACHE_H

// The per-shape cache of `--cache DIR` (the face features of labeling, the
// bases and descriptors of matching): matrices of doubles in NPY files, one per
// mesh file and key, named after the mesh and a hash of its absolute path, size
// and modification time and of the key, so that a changed mesh is never read
// stale.  The keys name the definitions of what they hold.

#include <cstddef>
#include <string>
#include <vector>

namespace toposig {

class Shape_cache
{
public:
  /// The cache of `mesh_path` in `dir` (created if needed; "" keeps nothing).
  Shape_cache(const std::string& dir, const std::string& mesh_path);

  /// Fills `values` (row-major) when an entry of `key` of `rows` x `columns`
  /// finite values is there; a missing, damaged or other-shaped file is a miss.
  bool find(const std::string& key, std::size_t rows, std::size_t columns, std::vector<double>& values) const;
  /// The same for an entry of any shape, which it gives.
  bool find_any(const std::string& key, std::vector<double>& values, std::size_t& rows, std::size_t& columns) const;
  /// Writes the entry (under a temporary name, then renamed); nothing without a folder.
  void store(const std::string& key, std::size_t columns, const std::vector<double>& values) const;

private:
  std::string file_of(const std::string& key) const;
  std::string m_dir, m_mesh;
};

} // namespace toposig

#endif // TOPOSIG_SHAPE_CACHE_H
