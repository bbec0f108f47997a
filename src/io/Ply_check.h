// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef TOPOSIG_PLY_CHECK_H
#define TOPOSIG_PLY_CHECK_H

#include <string>

namespace toposig {

/// Reads a PLY file as CGAL's reader (CGAL/IO/PLY.h, 5.5) will, and throws a
/// `Usage_error` naming the first thing that reader would mishandle instead of
/// refusing: an element count, or a list size, more than the file can hold (a
/// corrupt size would ask for gigabytes); a value that does not parse as its
/// type, or a file that ends before its data (the reader then takes an
/// uninitialized list size); a property before any element, or coordinates,
/// colours or indices of a type that the reader casts blindly (a null
/// dereference in release builds); a vertex without coordinates (the reader
/// would put it at the origin).
void check_ply_file(const std::string& path);

} // namespace toposig

#endif // TOPOSIG_PLY_CHECK_H
