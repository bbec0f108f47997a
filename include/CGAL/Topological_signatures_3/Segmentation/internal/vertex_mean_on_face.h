// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_TOPOLOGICAL_SIGNATURES_3_SEGMENTATION_INTERNAL_VERTEX_MEAN_ON_FACE_H
#define CGAL_TOPOLOGICAL_SIGNATURES_3_SEGMENTATION_INTERNAL_VERTEX_MEAN_ON_FACE_H

// How every per-vertex descriptor becomes a per-face one (the topological
// signature, the curvatures and neighbourhood PCA, the heat kernel
// signature): the plain mean over the face's vertices.

#include <CGAL/boost/graph/iterator.h>

#include <cstddef>

namespace CGAL {
namespace Topological_signatures_3 {
namespace internal {

// Writes in out[0], ..., out[columns - 1] the mean of row(v)[c] over the
// vertices v of face f.  `row(v)` returns anything indexable by the column (a
// pointer into a row-major array, a vector, a matrix row); it is kept alive
// while read.
template <typename FaceGraph, typename VertexRow, typename RandomAccessIterator>
void vertex_mean_on_face(const FaceGraph& g, typename boost::graph_traits<FaceGraph>::face_descriptor f,
                         std::size_t columns, const VertexRow& row, RandomAccessIterator out)
{
  for (std::size_t c = 0; c < columns; ++c) out[c] = 0.;
  std::size_t corners = 0;
  for (typename boost::graph_traits<FaceGraph>::vertex_descriptor v : vertices_around_face(halfedge(f, g), g)) {
    const auto& x = row(v);
    for (std::size_t c = 0; c < columns; ++c) out[c] += x[c];
    ++corners;
  }
  for (std::size_t c = 0; c < columns; ++c) out[c] /= double(corners);
}

} // namespace internal
} // namespace Topological_signatures_3
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIGNATURES_3_SEGMENTATION_INTERNAL_VERTEX_MEAN_ON_FACE_H
