// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_TOPOLOGICAL_SIGNATURES_3_SEGMENTATION_FACE_SIGNATURES_H
#define CGAL_TOPOLOGICAL_SIGNATURES_3_SEGMENTATION_FACE_SIGNATURES_H

/// \file face_signatures.h
/// The signature of a face, for labeling faces: the plain mean of the
/// signature vectors of its vertices.

#include <CGAL/Topological_signatures_3/Segmentation/internal/vertex_mean_on_face.h>

#include <CGAL/boost/graph/iterator.h>

#include <cstddef>
#include <stdexcept>
#include <vector>

namespace CGAL {
namespace Topological_signatures_3 {

/// \ingroup PkgTopologicalSignatures3Segmentation
/// Writes in `face_signature_map` the mean of the vectors of the vertices of
/// each face (for a triangle, `(X_a + X_b + X_c) / 3`).  The mean of vectors
/// that are 2-Lipschitz in the bottleneck distance of their diagrams keeps
/// that bound for the face.  A plain mean rather than one weighted by the
/// vertex areas: the three vertices of one face describe the same place, and
/// the weights would only add mesh-density noise.
///
/// \tparam VertexSignatureMap a `ReadablePropertyMap` from vertices to `std::vector<double>`,
///         all of the same length (e.g. filled by `compute_vertex_signatures()`).
/// \tparam FaceSignatureMap a `WritablePropertyMap` from faces to `std::vector<double>`.
template <typename FaceGraph, typename VertexSignatureMap, typename FaceSignatureMap>
void face_signatures(const FaceGraph& g, VertexSignatureMap vertex_signature_map, FaceSignatureMap face_signature_map)
{
  typedef typename boost::graph_traits<FaceGraph>::face_descriptor face_descriptor;
  typedef typename boost::graph_traits<FaceGraph>::vertex_descriptor vertex_descriptor;
  for (face_descriptor f : faces(g)) {
    const std::size_t columns = get(vertex_signature_map, target(halfedge(f, g), g)).size();
    // By value: a readable property map may return its vectors by value.
    const auto row = [&](vertex_descriptor v) {
      std::vector<double> x = get(vertex_signature_map, v);
      if (x.size() != columns) throw std::invalid_argument("face_signatures: vertex signatures of different lengths");
      return x;
    };
    std::vector<double> mean(columns);
    internal::vertex_mean_on_face(g, f, columns, row, mean.begin());
    put(face_signature_map, f, mean);
  }
}

} // namespace Topological_signatures_3
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIGNATURES_3_SEGMENTATION_FACE_SIGNATURES_H
