// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_TOPOLOGICAL_SIGNATURES_3_SHAPE_MATCHING_MATCHING_SHAPE_H
#define CGAL_TOPOLOGICAL_SIGNATURES_3_SHAPE_MATCHING_MATCHING_SHAPE_H

#include <CGAL/Topological_signatures_3/Shape_matching/Laplace_beltrami_basis.h>
#include <CGAL/Topological_signatures_3/internal/Compact_graph.h>

#include <Eigen/Dense>

#include <memory>

namespace CGAL {
namespace Topological_signatures_3 {

/// \ingroup PkgTopologicalSignatures3Matching
/// What the matching needs of one shape, computed once per shape by
/// `prepare_matching_shape()` (it may be cached): the basis and the probe
/// functions of the mesh scaled to unit area (so that the descriptors of shapes
/// of different sizes compare), and the graph of its edges for the geodesic
/// distortion of `map_quality()`.  Row `i` of every matrix is the vertex of
/// index `i` in the vertex index map the shape was prepared with.
struct Matching_shape
{
  Laplace_beltrami_basis basis;  ///< of the unit-area mesh
  Eigen::MatrixXd hks, wks;      ///< all times / energies, one column each
  Eigen::MatrixXd signatures;    ///< vertices x D (empty when not computed)
  double original_area = 0;      ///< area before scaling
  /// The edges of the unit-area mesh and the unfolded diagonals of its pairs of
  /// triangles, with their lengths (see `evaluate_maps()`); shared, read-only.
  std::shared_ptr<const internal::Compact_graph> surface_graph;
};

} // namespace Topological_signatures_3
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIGNATURES_3_SHAPE_MATCHING_MATCHING_SHAPE_H
