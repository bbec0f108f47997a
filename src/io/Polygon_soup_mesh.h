// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef TOPOSIG_POLYGON_SOUP_MESH_H
#define TOPOSIG_POLYGON_SOUP_MESH_H

#include "Mesh_io.h"

#include <cstddef>
#include <string>
#include <vector>

namespace toposig {

/// The mesh of a polygon soup, with the checks of `read_mesh()` (which calls
/// it): finite coordinates of magnitude at most 1e100 and extent at least
/// 1e-100, faces of 3 or more distinct vertices of the soup, faces that form a
/// manifold surface (reoriented, with a note on standard error naming `name`,
/// when only their orientations disagree).  Throws `Usage_error` with a message
/// that starts with `error_prefix`; `face_lines`, if not empty, gives each
/// face's line in a file.
Mesh polygon_soup_mesh(std::vector<Kernel::Point_3> points, std::vector<std::vector<std::size_t> > faces,
                       const std::string& name, const std::string& error_prefix,
                       const std::vector<std::size_t>& face_lines);

} // namespace toposig

#endif // TOPOSIG_POLYGON_SOUP_MESH_H
