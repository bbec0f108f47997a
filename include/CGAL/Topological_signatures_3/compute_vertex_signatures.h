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
/// Streams the persistence diagrams of the base vertices: for each base vertex
/// `v` (the `base_vertices` named parameter, all vertices by default), computes
/// its diagram as `vertex_persistence_diagram()` does and calls
/// `visitor(v, diagram)`.  `diagram` is a work array, valid only during the call.
/// One pipeline (distance backend, work arrays) per thread serves all the base
/// vertices of that thread, and all threads share the compact adjacency of the
/// mesh.  This is the function on which `compute_vertex_persistence_diagrams()`
/// and `compute_vertex_signatures()` are built; use it to reduce the diagrams on
/// the fly without storing them.
///
/// The base vertices go in groups: with the default `Dijkstra_distance` backend,
/// up to twelve nearby base vertices computed together by one multi-source run;
/// with the other backends, one base vertex, in the order of the range.  The
/// results do not depend on the groups, on the concurrency tag or on the number
/// of threads.  The `progress_callback` named parameter serves a progress bar, a
/// check for Ctrl-C or a time limit without cutting the base vertices into
/// pieces, which would split the groups.
///
/// \tparam ConcurrencyTag `CGAL::Sequential_tag` (default): the visitor is called
///         from the calling thread, once per base vertex, in an order fixed by
///         the mesh and the range (with the default Dijkstra backend, nearby base
///         vertices are visited one after another, so not in the order of the
///         range; with the other backends, in the order of the range): the
///         vertex argument says which diagram is which.  `CGAL::Parallel_tag`
///         (needs TBB, `CGAL_LINKED_WITH_TBB`, else a `static_assert` fails):
///         the groups are spread over TBB threads and the visitor is called
///         concurrently, in no given order; with `number_of_threads(1)`, or
///         when the base vertices make a single group, it runs sequentially.
/// \tparam Graph a model of `VertexPointGraph` (plus `FaceListGraph` and
///         `HalfedgeListGraph` for the exact and heat backends).
/// \tparam Visitor a model of `PersistenceDiagramVisitor`, callable as
///         `visitor(vertex_descriptor, const Persistence_diagram&)`; taken by
///         value, and shared by all threads.
/// \tparam NamedParameters a sequence of named parameters.
///
/// \param g the mesh.
/// \param visitor called once per base vertex; its exceptions propagate.
/// \param np an optional sequence of named parameters among the ones listed below.
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{distance_backend}
///     \cgalParamDescription{how the distance function `f_x` of a base vertex is computed}
///     \cgalParamType{`Dijkstra_distance`, `Boost_dijkstra_distance`, `Exact_geodesic_distance` or
///                    `Heat_method_distance<Mode>`}
///     \cgalParamDefault{`Dijkstra_distance()`}
///     \cgalParamExtra{The exact and heat backends need a triangle mesh whose faces have non-zero area and
///                     edges a length between 1e-60 and 1e60; the heat backend also needs every vertex on a face.}
///   \cgalParamNEnd
///   \cgalParamNBegin{edge_weight_map}
///     \cgalParamDescription{a property map associating a weight to each edge of `g`: the distances of the two
///                           Dijkstra backends are the lengths of the shortest paths for these weights}
///     \cgalParamType{a class model of `ReadablePropertyMap` with `boost::graph_traits<Graph>::%edge_descriptor`
///                    as key type and a number type convertible to `double` as value type}
///     \cgalParamDefault{the Euclidean length of the edge}
///     \cgalParamExtra{Each weight must be finite and non-negative, and their sum at most the largest `double`.
///                     The exact and heat backends ignore this parameter.}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{a property map associating points to the vertices of `g`}
///     \cgalParamType{a class model of `ReadablePropertyMap` with `boost::graph_traits<Graph>::%vertex_descriptor`
///                    as key type and a point type of a \cgal Kernel as value type}
///     \cgalParamDefault{`boost::get(CGAL::vertex_point, g)`}
///     \cgalParamExtra{Every coordinate must be finite and at most 1e150 in magnitude, whatever the backend.
///                     An internal property map for `CGAL::vertex_point_t` must be available in `Graph` even
///                     when this parameter is given (see `VertexPointGraph`).}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_index_map}
///     \cgalParamDescription{a property map associating to each vertex of `g` a unique index between `0` and
///                           `num_vertices(g) - 1`: the indices of the saddles and peaks, and of the tie rule
///                           (of two equal distances, the smaller index comes first)}
///     \cgalParamType{a class model of `ReadablePropertyMap` with `boost::graph_traits<Graph>::%vertex_descriptor`
///                    as key type and `std::size_t` as value type}
///     \cgalParamDefault{an automatically indexed internal map}
///   \cgalParamNEnd
///   \cgalParamNBegin{halfedge_index_map}
///     \cgalParamDescription{a property map associating to each halfedge of `g` a unique index between `0` and
///                           `num_halfedges(g) - 1`, passed to `CGAL::Surface_mesh_shortest_path`}
///     \cgalParamType{a class model of `ReadablePropertyMap` with `boost::graph_traits<Graph>::%halfedge_descriptor`
///                    as key type and `std::size_t` as value type}
///     \cgalParamDefault{an automatically indexed internal map}
///     \cgalParamExtra{Read by the exact backend only.}
///   \cgalParamNEnd
///   \cgalParamNBegin{face_index_map}
///     \cgalParamDescription{a property map associating to each face of `g` a unique index between `0` and
///                           `num_faces(g) - 1`, passed to `CGAL::Surface_mesh_shortest_path`}
///     \cgalParamType{a class model of `ReadablePropertyMap` with `boost::graph_traits<Graph>::%face_descriptor`
///                    as key type and `std::size_t` as value type}
///     \cgalParamDefault{an automatically indexed internal map}
///     \cgalParamExtra{Read by the exact backend only.}
///   \cgalParamNEnd
///   \cgalParamNBegin{base_vertices}
///     \cgalParamDescription{the base vertices; a vertex listed twice is computed twice}
///     \cgalParamType{a range of `boost::graph_traits<Graph>::%vertex_descriptor`}
///     \cgalParamDefault{all the vertices of `g`, in the order of `vertices(g)`}
///     \cgalParamExtra{The range is copied into the named parameters (`std::cref(range)` avoids the copy).
///                     A vertex whose index is not in `[0, num_vertices(g))` throws `std::invalid_argument`
///                     before any base vertex is computed.}
///   \cgalParamNEnd
///   \cgalParamNBegin{number_of_threads}
///     \cgalParamDescription{the largest number of threads with `CGAL::Parallel_tag` (ignored otherwise);
///                           1 runs on the calling thread}
///     \cgalParamType{an integer type, converted to `std::size_t`}
///     \cgalParamDefault{0 (all cores, a TBB automatic arena)}
///   \cgalParamNEnd
///   \cgalParamNBegin{progress_callback}
///     \cgalParamDescription{called as `callback(done, total)` after each group of base vertices: `done` of the
///                           `total` base vertices are finished; returning `false` stops the run (the groups
///                           under way are finished, no other is started, and the function returns `false`)}
///     \cgalParamType{a callable as `bool callback(std::size_t done, std::size_t total)`}
///     \cgalParamDefault{none}
///     \cgalParamExtra{Never called from two threads at once (with `CGAL::Parallel_tag`, from any of them):
///                     it runs under a lock and must not start parallel work of its own.}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// \return `true` when every base vertex was visited, `false` when the
///         callback stopped the run.
/// \throws std::invalid_argument as `geodesic_distances()`; the checks of the
///         mesh and of every base vertex index are made before the first diagram
///         is computed.
/// \throws std::runtime_error as `geodesic_distances()` (heat backend).
///
/// Complexity, for `n` vertices and `E` edges: one construction of the backend
/// per thread (O(n + E) plus its set-up), then, per base vertex, the cost of one
/// diagram (see `vertex_persistence_diagram()`) and of the visitor.  Memory:
/// O(n + E) plus the backend's data per thread, whatever the number of base
/// vertices, and the list of base vertices; no n x n matrix.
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
/// (as `vertex_persistence_diagram()` computes it), building the distance
/// backend once (per thread): `put(diagrams, v, diagram)` for each base vertex
/// `v`.  Only the entries of the base vertices are written.
///
/// \tparam ConcurrencyTag `CGAL::Sequential_tag` (default) or `CGAL::Parallel_tag`
///         (needs TBB; `put` is then called concurrently for different keys,
///         which the map must accept, as CGAL's vertex property maps do), as for
///         `visit_vertex_persistence_diagrams()`.  The results do not depend on it.
/// \tparam Graph a model of `VertexPointGraph` (plus `FaceListGraph` and
///         `HalfedgeListGraph` for the exact and heat backends).
/// \tparam VertexDiagramMap a model of `WritablePropertyMap` with
///         `boost::graph_traits<Graph>::%vertex_descriptor` as key type and
///         `Persistence_diagram` as value type, for instance
///         `get(CGAL::dynamic_vertex_property_t<Persistence_diagram>(), g)`.
/// \tparam NamedParameters a sequence of named parameters.
///
/// \param g the mesh.
/// \param diagrams receives the diagrams.
/// \param np an optional sequence of named parameters among the ones listed below.
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{distance_backend}
///     \cgalParamDescription{how the distance function `f_x` of a base vertex is computed}
///     \cgalParamType{`Dijkstra_distance`, `Boost_dijkstra_distance`, `Exact_geodesic_distance` or
///                    `Heat_method_distance<Mode>`}
///     \cgalParamDefault{`Dijkstra_distance()`}
///     \cgalParamExtra{The exact and heat backends need a triangle mesh whose faces have non-zero area and
///                     edges a length between 1e-60 and 1e60; the heat backend also needs every vertex on a face.}
///   \cgalParamNEnd
///   \cgalParamNBegin{edge_weight_map}
///     \cgalParamDescription{a property map associating a weight to each edge of `g`: the distances of the two
///                           Dijkstra backends are the lengths of the shortest paths for these weights}
///     \cgalParamType{a class model of `ReadablePropertyMap` with `boost::graph_traits<Graph>::%edge_descriptor`
///                    as key type and a number type convertible to `double` as value type}
///     \cgalParamDefault{the Euclidean length of the edge}
///     \cgalParamExtra{Each weight must be finite and non-negative, and their sum at most the largest `double`.
///                     The exact and heat backends ignore this parameter.}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{a property map associating points to the vertices of `g`}
///     \cgalParamType{a class model of `ReadablePropertyMap` with `boost::graph_traits<Graph>::%vertex_descriptor`
///                    as key type and a point type of a \cgal Kernel as value type}
///     \cgalParamDefault{`boost::get(CGAL::vertex_point, g)`}
///     \cgalParamExtra{Every coordinate must be finite and at most 1e150 in magnitude, whatever the backend.
///                     An internal property map for `CGAL::vertex_point_t` must be available in `Graph` even
///                     when this parameter is given (see `VertexPointGraph`).}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_index_map}
///     \cgalParamDescription{a property map associating to each vertex of `g` a unique index between `0` and
///                           `num_vertices(g) - 1`: the indices of the saddles and peaks, and of the tie rule
///                           (of two equal distances, the smaller index comes first)}
///     \cgalParamType{a class model of `ReadablePropertyMap` with `boost::graph_traits<Graph>::%vertex_descriptor`
///                    as key type and `std::size_t` as value type}
///     \cgalParamDefault{an automatically indexed internal map}
///   \cgalParamNEnd
///   \cgalParamNBegin{halfedge_index_map}
///     \cgalParamDescription{a property map associating to each halfedge of `g` a unique index between `0` and
///                           `num_halfedges(g) - 1`, passed to `CGAL::Surface_mesh_shortest_path`}
///     \cgalParamType{a class model of `ReadablePropertyMap` with `boost::graph_traits<Graph>::%halfedge_descriptor`
///                    as key type and `std::size_t` as value type}
///     \cgalParamDefault{an automatically indexed internal map}
///     \cgalParamExtra{Read by the exact backend only.}
///   \cgalParamNEnd
///   \cgalParamNBegin{face_index_map}
///     \cgalParamDescription{a property map associating to each face of `g` a unique index between `0` and
///                           `num_faces(g) - 1`, passed to `CGAL::Surface_mesh_shortest_path`}
///     \cgalParamType{a class model of `ReadablePropertyMap` with `boost::graph_traits<Graph>::%face_descriptor`
///                    as key type and `std::size_t` as value type}
///     \cgalParamDefault{an automatically indexed internal map}
///     \cgalParamExtra{Read by the exact backend only.}
///   \cgalParamNEnd
///   \cgalParamNBegin{base_vertices}
///     \cgalParamDescription{the base vertices; a vertex listed twice is computed twice}
///     \cgalParamType{a range of `boost::graph_traits<Graph>::%vertex_descriptor`}
///     \cgalParamDefault{all the vertices of `g`, in the order of `vertices(g)`}
///     \cgalParamExtra{The range is copied into the named parameters (`std::cref(range)` avoids the copy).
///                     A vertex whose index is not in `[0, num_vertices(g))` throws `std::invalid_argument`
///                     before any base vertex is computed.}
///   \cgalParamNEnd
///   \cgalParamNBegin{number_of_threads}
///     \cgalParamDescription{the largest number of threads with `CGAL::Parallel_tag` (ignored otherwise);
///                           1 runs on the calling thread}
///     \cgalParamType{an integer type, converted to `std::size_t`}
///     \cgalParamDefault{0 (all cores, a TBB automatic arena)}
///   \cgalParamNEnd
///   \cgalParamNBegin{progress_callback}
///     \cgalParamDescription{called as `callback(done, total)` after each group of base vertices: `done` of the
///                           `total` base vertices are finished; returning `false` stops the run (the groups
///                           under way are finished, no other is started, and the function returns `false`)}
///     \cgalParamType{a callable as `bool callback(std::size_t done, std::size_t total)`}
///     \cgalParamDefault{none}
///     \cgalParamExtra{Never called from two threads at once (with `CGAL::Parallel_tag`, from any of them):
///                     it runs under a lock and must not start parallel work of its own.}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// \return `true` when every base vertex was done, `false` when the callback
///         stopped the run (some entries are then not written).
/// \throws std::invalid_argument as `visit_vertex_persistence_diagrams()`.
/// \throws std::runtime_error as `geodesic_distances()` (heat backend).
///
/// Complexity: as `visit_vertex_persistence_diagrams()`; the map stores all the
/// diagrams (one `Persistence_point`, 32 bytes on common 64-bit platforms, per point).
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
/// (as `vertex_signature()` computes it), streaming one base vertex at a time
/// with one distance backend per thread: `put(signatures, v, s)` for each base
/// vertex `v`, `s` a `std::vector<double>` of exactly `D` values.  Only the
/// entries of the base vertices are written; the diagrams are not kept.
///
/// \tparam ConcurrencyTag `CGAL::Sequential_tag` (default) or `CGAL::Parallel_tag`
///         (needs TBB; `put` is then called concurrently for different keys), as
///         for `visit_vertex_persistence_diagrams()`.  The results do not depend on it.
/// \tparam Graph a model of `VertexPointGraph` (plus `FaceListGraph` and
///         `HalfedgeListGraph` for the exact and heat backends).
/// \tparam VertexSignatureMap a model of `WritablePropertyMap` with
///         `boost::graph_traits<Graph>::%vertex_descriptor` as key type and
///         `std::vector<double>` as value type.
/// \tparam NamedParameters a sequence of named parameters.
///
/// \param g the mesh.
/// \param signatures receives the vectors.
/// \param np an optional sequence of named parameters among the ones listed below.
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{distance_backend}
///     \cgalParamDescription{how the distance function `f_x` of a base vertex is computed}
///     \cgalParamType{`Dijkstra_distance`, `Boost_dijkstra_distance`, `Exact_geodesic_distance` or
///                    `Heat_method_distance<Mode>`}
///     \cgalParamDefault{`Dijkstra_distance()`}
///     \cgalParamExtra{The exact and heat backends need a triangle mesh whose faces have non-zero area and
///                     edges a length between 1e-60 and 1e60; the heat backend also needs every vertex on a face.}
///   \cgalParamNEnd
///   \cgalParamNBegin{edge_weight_map}
///     \cgalParamDescription{a property map associating a weight to each edge of `g`: the distances of the two
///                           Dijkstra backends are the lengths of the shortest paths for these weights}
///     \cgalParamType{a class model of `ReadablePropertyMap` with `boost::graph_traits<Graph>::%edge_descriptor`
///                    as key type and a number type convertible to `double` as value type}
///     \cgalParamDefault{the Euclidean length of the edge}
///     \cgalParamExtra{Each weight must be finite and non-negative, and their sum at most the largest `double`.
///                     The exact and heat backends ignore this parameter.}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{a property map associating points to the vertices of `g`}
///     \cgalParamType{a class model of `ReadablePropertyMap` with `boost::graph_traits<Graph>::%vertex_descriptor`
///                    as key type and a point type of a \cgal Kernel as value type}
///     \cgalParamDefault{`boost::get(CGAL::vertex_point, g)`}
///     \cgalParamExtra{Every coordinate must be finite and at most 1e150 in magnitude, whatever the backend.
///                     An internal property map for `CGAL::vertex_point_t` must be available in `Graph` even
///                     when this parameter is given (see `VertexPointGraph`).}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_index_map}
///     \cgalParamDescription{a property map associating to each vertex of `g` a unique index between `0` and
///                           `num_vertices(g) - 1`: the indices of the saddles and peaks, and of the tie rule
///                           (of two equal distances, the smaller index comes first)}
///     \cgalParamType{a class model of `ReadablePropertyMap` with `boost::graph_traits<Graph>::%vertex_descriptor`
///                    as key type and `std::size_t` as value type}
///     \cgalParamDefault{an automatically indexed internal map}
///   \cgalParamNEnd
///   \cgalParamNBegin{halfedge_index_map}
///     \cgalParamDescription{a property map associating to each halfedge of `g` a unique index between `0` and
///                           `num_halfedges(g) - 1`, passed to `CGAL::Surface_mesh_shortest_path`}
///     \cgalParamType{a class model of `ReadablePropertyMap` with `boost::graph_traits<Graph>::%halfedge_descriptor`
///                    as key type and `std::size_t` as value type}
///     \cgalParamDefault{an automatically indexed internal map}
///     \cgalParamExtra{Read by the exact backend only.}
///   \cgalParamNEnd
///   \cgalParamNBegin{face_index_map}
///     \cgalParamDescription{a property map associating to each face of `g` a unique index between `0` and
///                           `num_faces(g) - 1`, passed to `CGAL::Surface_mesh_shortest_path`}
///     \cgalParamType{a class model of `ReadablePropertyMap` with `boost::graph_traits<Graph>::%face_descriptor`
///                    as key type and `std::size_t` as value type}
///     \cgalParamDefault{an automatically indexed internal map}
///     \cgalParamExtra{Read by the exact backend only.}
///   \cgalParamNEnd
///   \cgalParamNBegin{signature_dimension}
///     \cgalParamDescription{the number `D` of values written; 0 writes nothing}
///     \cgalParamType{an integer type, converted to `std::size_t`}
///     \cgalParamDefault{`default_signature_dimension` (10)}
///     \cgalParamExtra{A negative value throws `std::invalid_argument`.}
///   \cgalParamNEnd
///   \cgalParamNBegin{use_log_scaling}
///     \cgalParamDescription{whether every coordinate of the diagram is first mapped by `t -> log(1 + t)`
///                           (`+infinity` stays `+infinity`)}
///     \cgalParamType{Boolean}
///     \cgalParamDefault{`true`}
///   \cgalParamNEnd
///   \cgalParamNBegin{add_eccentricity_term}
///     \cgalParamDescription{whether the first value is the (scaled) eccentricity, the largest birth of an
///                           essential point (0 when there is none), followed by the `D - 1` largest pairwise terms}
///     \cgalParamType{Boolean}
///     \cgalParamDefault{`false`}
///   \cgalParamNEnd
///   \cgalParamNBegin{ball_radius}
///     \cgalParamDescription{a radius `R`, in the units of the distances (before the scaling): the vector of the
///                           diagram of `min(f_x, R)`, the local signature of the geodesic ball of radius `R`
///                           (see `signature_vector()`)}
///     \cgalParamType{`double`}
///     \cgalParamDefault{`+infinity` (the whole mesh)}
///     \cgalParamExtra{A NaN or `-infinity` radius, or one of at most -1 with the log scaling, throws
///                     `std::invalid_argument`.}
///   \cgalParamNEnd
///   \cgalParamNBegin{base_vertices}
///     \cgalParamDescription{the base vertices; a vertex listed twice is computed twice}
///     \cgalParamType{a range of `boost::graph_traits<Graph>::%vertex_descriptor`}
///     \cgalParamDefault{all the vertices of `g`, in the order of `vertices(g)`}
///     \cgalParamExtra{The range is copied into the named parameters (`std::cref(range)` avoids the copy).
///                     A vertex whose index is not in `[0, num_vertices(g))` throws `std::invalid_argument`
///                     before any base vertex is computed.}
///   \cgalParamNEnd
///   \cgalParamNBegin{number_of_threads}
///     \cgalParamDescription{the largest number of threads with `CGAL::Parallel_tag` (ignored otherwise);
///                           1 runs on the calling thread}
///     \cgalParamType{an integer type, converted to `std::size_t`}
///     \cgalParamDefault{0 (all cores, a TBB automatic arena)}
///   \cgalParamNEnd
///   \cgalParamNBegin{progress_callback}
///     \cgalParamDescription{called as `callback(done, total)` after each group of base vertices: `done` of the
///                           `total` base vertices are finished; returning `false` stops the run (the groups
///                           under way are finished, no other is started, and the function returns `false`)}
///     \cgalParamType{a callable as `bool callback(std::size_t done, std::size_t total)`}
///     \cgalParamDefault{none}
///     \cgalParamExtra{Never called from two threads at once (with `CGAL::Parallel_tag`, from any of them):
///                     it runs under a lock and must not start parallel work of its own.}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// \return `true` when every base vertex was done, `false` when the callback
///         stopped the run (some entries are then not written).
/// \throws std::invalid_argument as `visit_vertex_persistence_diagrams()`, and
///         as `signature_vector()` on its named parameters, checked before any
///         distance is computed, even when `base_vertices` is empty.
/// \throws std::runtime_error as `geodesic_distances()` (heat backend).
///
/// Complexity: as `visit_vertex_persistence_diagrams()`, plus `signature_vector()`
/// per base vertex.  Memory: O(n + E) plus the backend's data per thread, and the
/// `D` values per base vertex stored in the map.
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
