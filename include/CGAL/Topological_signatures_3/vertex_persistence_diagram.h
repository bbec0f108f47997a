// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_TOPOLOGICAL_SIGNATURES_3_VERTEX_PERSISTENCE_DIAGRAM_H
#define CGAL_TOPOLOGICAL_SIGNATURES_3_VERTEX_PERSISTENCE_DIAGRAM_H

#include <CGAL/Topological_signatures_3/Persistence_diagram.h>
#include <CGAL/Topological_signatures_3/internal/Base_vertex_pipeline.h>
#include <CGAL/Topological_signatures_3/parameters.h>
#include <CGAL/Topological_signatures_3/signature_vector.h>

#include <iterator>

namespace CGAL {
namespace Topological_signatures_3 {

/// \ingroup PkgTopologicalSignatures3Ref
/// Computes the persistence diagram of a base vertex `x` (SPEC section 2): the
/// 0-dimensional diagram of the superlevel sets of `f_x` on the component of `x`,
/// in the convention of the geodesic balls, with its essential point
/// `(eccentricity of x, +infinity)`.  Saddles and peaks are vertex indices.
/// Named parameters: those of `geodesic_distances()`.  To compute the diagrams
/// of many vertices, use `compute_vertex_persistence_diagrams()`, which builds
/// the distance backend once.
template <typename Graph, typename CGAL_NP_TEMPLATE_PARAMETERS>
Persistence_diagram vertex_persistence_diagram(const Graph& g,
                                               typename boost::graph_traits<Graph>::vertex_descriptor x,
                                               const CGAL_NP_CLASS& np = parameters::default_values())
{
  internal::Base_vertex_pipeline<Graph, CGAL_NP_CLASS> pipeline(g, np);
  return pipeline.diagram(pipeline.index_of(x));
}

/// \ingroup PkgTopologicalSignatures3Ref
/// Computes the vector signature of a base vertex: `signature_vector()` of its
/// diagram.  Named parameters: those of `geodesic_distances()` and of
/// `signature_vector()`.  `out` receives `D` values.
template <typename Graph, typename OutputIterator, typename CGAL_NP_TEMPLATE_PARAMETERS>
OutputIterator vertex_signature(const Graph& g, typename boost::graph_traits<Graph>::vertex_descriptor x,
                                OutputIterator out, const CGAL_NP_CLASS& np = parameters::default_values())
{
  internal::signature_parameters(np); // refuses bad parameters before any distance
  return signature_vector(vertex_persistence_diagram(g, x, np), out, np);
}

} // namespace Topological_signatures_3
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIGNATURES_3_VERTEX_PERSISTENCE_DIAGRAM_H
