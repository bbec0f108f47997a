// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_TOPOLOGICAL_SIGNATURES_3_COMPUTE_VERTEX_SIGNATURES_H
#define CGAL_TOPOLOGICAL_SIGNATURES_3_COMPUTE_VERTEX_SIGNATURES_H

#include <CGAL/Topological_signatures_3/Persistence_diagram.h>
#include <CGAL/Topological_signatures_3/internal/Base_vertex_pipeline.h>
#include <CGAL/Topological_signatures_3/parameters.h>
#include <CGAL/Topological_signatures_3/signature_vector.h>

#include <CGAL/boost/graph/iterator.h>

#include <iterator>
#include <vector>

namespace CGAL {
namespace Topological_signatures_3 {
/// \ingroup PkgTopologicalSignatures3Ref
/// Streams the persistence diagrams of the base vertices: calls
/// `visitor(v, diagram)` for each base vertex `v` chosen by the `base_vertices`
/// named parameter (all vertices by default), in that range's order, with one
/// distance backend, adjacency and set of work arrays for all of them.  Memory
/// is O(vertices + edges), whatever the number of base vertices; `diagram` is
/// only valid during the call.
///
/// \tparam Visitor callable as `visitor(vertex_descriptor, const Persistence_diagram&)`.
/// \param np optional named parameters: those of `geodesic_distances()`, and
///        `base_vertices`: a range of vertex descriptors.
template <typename Graph, typename Visitor, typename CGAL_NP_TEMPLATE_PARAMETERS>
void visit_vertex_persistence_diagrams(const Graph& g, Visitor visitor,
                                       const CGAL_NP_CLASS& np = parameters::default_values())
{
  typedef CGAL_NP_CLASS NamedParameters;
  internal::Base_vertex_pipeline<Graph, NamedParameters> pipeline(g, np);
  Persistence_diagram diagram;
  auto run = [&](typename boost::graph_traits<Graph>::vertex_descriptor v) {
    diagram.clear();
    pipeline.diagram(pipeline.index_of(v), std::back_inserter(diagram));
    visitor(v, static_cast<const Persistence_diagram&>(diagram));
  };
  if constexpr (parameters::is_default_parameter<NamedParameters, internal_np::base_vertices_t>::value) {
    for (auto v : make_range(vertices(g))) run(v);
  } else {
    for (auto v : parameters::get_parameter_reference(np, internal_np::base_vertices)) run(v);
  }
}

/// \ingroup PkgTopologicalSignatures3Ref
/// Fills a vertex property map with the persistence diagram of each base vertex
/// (see `vertex_persistence_diagram()`), building the distance backend once.
///
/// \tparam VertexDiagramMap a `WritablePropertyMap` from vertices to `Persistence_diagram`,
///         for instance `get(CGAL::dynamic_vertex_property_t<Persistence_diagram>(), g)`.
/// \param np optional named parameters: those of `geodesic_distances()`, and
///        `base_vertices`: a range of vertex descriptors, all vertices by default.
///        Only the base vertices' entries are written.
template <typename Graph, typename VertexDiagramMap, typename CGAL_NP_TEMPLATE_PARAMETERS>
void compute_vertex_persistence_diagrams(const Graph& g, VertexDiagramMap diagrams,
                                         const CGAL_NP_CLASS& np = parameters::default_values())
{
  visit_vertex_persistence_diagrams(g, [&](auto v, const Persistence_diagram& d) { put(diagrams, v, d); }, np);
}

/// \ingroup PkgTopologicalSignatures3Ref
/// Fills a vertex property map with the vector signature of each base vertex
/// (see `signature_vector()`), streaming one base vertex at a time.
///
/// \tparam VertexSignatureMap a `WritablePropertyMap` from vertices to `std::vector<double>`.
/// \param np optional named parameters: those of `geodesic_distances()`, of
///        `signature_vector()`, and `base_vertices`.
template <typename Graph, typename VertexSignatureMap, typename CGAL_NP_TEMPLATE_PARAMETERS>
void compute_vertex_signatures(const Graph& g, VertexSignatureMap signatures,
                               const CGAL_NP_CLASS& np = parameters::default_values())
{
  std::vector<double> signature;
  visit_vertex_persistence_diagrams(
      g,
      [&](auto v, const Persistence_diagram& d) {
        signature.clear();
        signature_vector(d, std::back_inserter(signature), np);
        put(signatures, v, signature);
      },
      np);
}

} // namespace Topological_signatures_3
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIGNATURES_3_COMPUTE_VERTEX_SIGNATURES_H
