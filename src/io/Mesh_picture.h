// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef TOPOSIG_MESH_PICTURE_H
#define TOPOSIG_MESH_PICTURE_H

// A mesh coloured by a value per vertex, drawn as a PNG picture with cairo
// (orthographic view, painter's algorithm): the picture of `toposig render`.

#include "Array_io.h"
#include "Mesh_io.h"

#include <ostream>
#include <string>
#include <vector>

namespace toposig {

/// Whether this build draws pictures (it has cairo).
bool can_write_png();

/// The colours of a picture: one per vertex, interpolated over the faces, or
/// one per face (by face index) when `face` is not empty; and a colour bar of
/// viridis from `low` to `high` named `legend`, unless `legend` is empty.
struct Mesh_colouring
{
  std::vector<Rgb> vertex, face;
  std::string legend;
  double low = 0, high = 0;
};

/// `value` per vertex in viridis over its range, with the colour bar.
Mesh_colouring viridis_colouring(const std::vector<double>& value, const std::string& legend);
/// A label per face, each label its colour (a qualitative palette, repeated past 20 labels).
Mesh_colouring label_colouring(const std::vector<std::size_t>& face_labels);
/// Each vertex coloured by its position: x, y, z as red, green, blue over the
/// bounding box; carried through a map, the usual picture of a correspondence.
Mesh_colouring position_colouring(const Mesh& mesh);

/// Draws `mesh` seen along `view` (from the eye into the scene), coloured by
/// `colouring`, shaded by the face normals, `title` above; writes the PNG of
/// `width` x `height` pixels to `out`.  Throws `std::runtime_error` when cairo fails.
void write_mesh_png(std::ostream& out, const Mesh& mesh, const Mesh_colouring& colouring, const Kernel::Vector_3& view,
                    int width, int height, bool edges, const std::string& title);

} // namespace toposig

#endif // TOPOSIG_MESH_PICTURE_H
