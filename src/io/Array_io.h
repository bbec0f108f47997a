// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef TOPOSIG_ARRAY_IO_H
#define TOPOSIG_ARRAY_IO_H

// Arrays to and from other tools: NumPy .npy files (the signatures written, the
// feature cache and imported vertex signatures read), and a PLY mesh carrying
// the signatures as vertex properties.

#include "Mesh_io.h"

#include <cstddef>
#include <ostream>
#include <string>
#include <vector>

namespace toposig {

/// An 8-bit RGB colour.
struct Rgb
{
  unsigned char r, g, b;
};

/// Viridis at `t` in [0, 1] (clamped): the ramp of the PLY colours and of the plots.
Rgb viridis(double t);

/// NPY format 1.0: float64 little-endian, C order, shape (rows.size(), columns);
/// each row must have `columns` values.
void write_npy(std::ostream& out, const std::vector<const std::vector<double>*>& rows, std::size_t columns);

/// The same from a row-major matrix of `values.size() / columns` rows.
void write_npy(std::ostream& out, const std::vector<double>& values, std::size_t columns);

/// Reads a float64 NPY file of two dimensions (C order); throws `Usage_error`
/// naming the file when it is not one.
std::vector<double> read_npy_matrix(const std::string& path, std::size_t& rows, std::size_t& columns);

/// Binary little-endian PLY of the whole mesh: vertex `x y z`, then `s0` ...
/// `s<columns-1>` (NaN where `values[v]` is empty: not a base vertex), then
/// `red green blue` from a viridis-like ramp of component `color_by` over the
/// base vertices (grey for the others); faces as vertex index lists.
/// `values` is indexed by vertex index.
void write_ply(std::ostream& out, const Mesh& mesh, const std::vector<std::vector<double> >& values,
               std::size_t columns, std::size_t color_by);

} // namespace toposig

#endif // TOPOSIG_ARRAY_IO_H
