// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef TOPOSIG_MESH_PICTURE_H
#define TOPOSIG_MESH_PICTURE_H

// A mesh coloured by a value per vertex, drawn as a PNG picture with cairo
// (orthographic view, painter's algorithm): the picture of `toposig render`.

#include "Mesh_io.h"

#include <ostream>
#include <string>
#include <vector>

namespace toposig {

/// Whether this build draws pictures (it has cairo).
bool can_write_png();

/// Draws `mesh` seen along `view` (from the eye into the scene), coloured by
/// `value` (viridis over its range, with a colour bar named `legend`), shaded
/// by the face normals, `title` above; writes the PNG of `width` x `height`
/// pixels to `out`.  Throws `std::runtime_error` when cairo fails.
void write_mesh_png(std::ostream& out, const Mesh& mesh, const std::vector<double>& value, const Kernel::Vector_3& view,
                    int width, int height, bool edges, const std::string& title, const std::string& legend);

} // namespace toposig

#endif // TOPOSIG_MESH_PICTURE_H
