// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_TOPOLOGICAL_SIGNATURES_3_COMPUTE_VERTEX_SIGNATURES_H
#define CGAL_TOPOLOGICAL_SIGNATURES_3_COMPUTE_VERTEX_SIGNATURES_H

#include <CGAL/Topological_signatures_3/Persistence_diagram.h>
#include <CGAL/Topological_signatures_3/internal/for_each_base_vertex.h>
#include <CGAL/Topological_signatures_3/parameters.h>
#include <CGAL/Topological_signatures_3/signature_vector.h>

#include <CGAL/tags.h>

#include <iterator>
#include <vector>

namespace CGAL {
namespace Topological_signatures_3 {

/// \ingroup PkgTopologicalSignatures3Ref
/// Streams the persistence diagrams of the base vertices: calls
/// `visitor(v, diagram)` for each base vertex `v` chosen by the `base_vertices`
/// named parameter (all vertices by default), with one distance backend,
/// adjacency and set of work arrays per thread.  Memory is O(vertices + edges)
/// per thread, whatever the number of base vertices; `diagram` is only valid
/// during the call.
///
/// \tparam ConcurrencyTag `CGAL::Sequential_tag` (default): the visitor is called
///         from the calling thread, once per base vertex, in an order fixed by
///         the mesh and the list of base vertices (with the default Dijkstra
///         backend, nearby base vertices are computed together and visited one
///         after another; with the other backends, in the order of the list).
///         `CGAL::Parallel_tag` (needs TBB):
///         it is called concurrently from several threads, in no given order.
/// \tparam Visitor callable as `visitor(vertex_descriptor, const Persistence_diagram&)`.
/// \param np optional named parameters: those of `geodesic_distances()`;
///        `base_vertices`, a range of vertex descriptors; `number_of_threads`
///        (`Parallel_tag` only; 0, the default, for all cores);
///        `progress_callback`, a callable as `bool callback(std::size_t done,
///        std::size_t total)`, called after each group of base vertices (never
///        from two threads at once, with `Parallel_tag` from any of them):
///        `done` of the `total` base vertices are visited; returning `false`
///        stops the run (the groups under way are finished, none is started).
///        It runs under a lock: it must not start parallel work of its own.
/// \return `true` when every base vertex was visited, `false` when the
///         callback stopped the run.
template <typename ConcurrencyTag = CGAL::Sequential_tag, typename Graph, typename Visitor,
          typename CGAL_NP_TEMPLATE_PARAMETERS>
bool visit_vertex_persistence_diagrams(const Graph& g, Visitor visitor,
                                       const CGAL_NP_CLASS& np = parameters::default_values())
{
  typedef internal::Base_vertex_pipeline<Graph, CGAL_NP_CLASS> Pipeline;
  return internal::for_each_base_vertex<ConcurrencyTag>(g, np, [&visitor](Pipeline& pipeline, std::size_t, auto v) {
    visitor(v, pipeline.diagram(pipeline.index_of(v)));
  });
}

/// \ingroup PkgTopologicalSignatures3Ref
/// Fills a vertex property map with the persistence diagram of each base vertex
/// (see `vertex_persistence_diagram()`), building the distance backend once.
///
/// \tparam ConcurrencyTag `CGAL::Sequential_tag` (default) or `CGAL::Parallel_tag`
///         (needs TBB; the map must accept concurrent writes to different keys,
///         as CGAL's vertex property maps do).  The results do not depend on it.
/// \tparam VertexDiagramMap a `WritablePropertyMap` from vertices to `Persistence_diagram`,
///         for instance `get(CGAL::dynamic_vertex_property_t<Persistence_diagram>(), g)`.
/// \param np optional named parameters: those of `geodesic_distances()`,
///        `base_vertices` (all vertices by default; only their entries are
///        written), `number_of_threads` and `progress_callback` (see
///        `visit_vertex_persistence_diagrams()`).
/// \return `true` when every base vertex was done, `false` when the callback
///         stopped the run (some entries are then not written).
template <typename ConcurrencyTag = CGAL::Sequential_tag, typename Graph, typename VertexDiagramMap,
          typename CGAL_NP_TEMPLATE_PARAMETERS>
bool compute_vertex_persistence_diagrams(const Graph& g, VertexDiagramMap diagrams,
                                         const CGAL_NP_CLASS& np = parameters::default_values())
{
  return visit_vertex_persistence_diagrams<ConcurrencyTag>(
      g, [&](auto v, const Persistence_diagram& d) { put(diagrams, v, d); }, np);
}

/// \ingroup PkgTopologicalSignatures3Ref
/// Fills a vertex property map with the vector signature of each base vertex
/// (see `signature_vector()`), streaming one base vertex at a time per thread.
///
/// \tparam ConcurrencyTag as for `compute_vertex_persistence_diagrams()`.
/// \tparam VertexSignatureMap a `WritablePropertyMap` from vertices to `std::vector<double>`.
/// \param np optional named parameters: those of `geodesic_distances()`, of
///        `signature_vector()`, `base_vertices`, `number_of_threads` and
///        `progress_callback` (see `visit_vertex_persistence_diagrams()`).
/// \return `true` when every base vertex was done, `false` when the callback
///         stopped the run (some entries are then not written).
template <typename ConcurrencyTag = CGAL::Sequential_tag, typename Graph, typename VertexSignatureMap,
          typename CGAL_NP_TEMPLATE_PARAMETERS>
bool compute_vertex_signatures(const Graph& g, VertexSignatureMap signatures,
                               const CGAL_NP_CLASS& np = parameters::default_values())
{
  internal::signature_parameters(np); // refuses bad parameters before any distance
  return visit_vertex_persistence_diagrams<ConcurrencyTag>(
      g,
      [&](auto v, const Persistence_diagram& d) {
        std::vector<double> signature;
        signature_vector(d, std::back_inserter(signature), np);
        put(signatures, v, signature);
      },
      np);
}

} // namespace Topological_signatures_3
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIGNATURES_3_COMPUTE_VERTEX_SIGNATURES_H
