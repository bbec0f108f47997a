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
/// in the convention of the geodesic balls.
///
/// The vertices reachable from `x` are ordered by decreasing `f_x`, ties by
/// increasing vertex index; a vertex with no earlier neighbour starts a component
/// (its peak); a vertex touching several components merges them into the one of
/// earliest peak, and each other component, of peak `p`, dies there (saddle `s`),
/// giving the point `(f_x(s), f_x(p))`.  Points with `birth == death` are dropped.
/// The component that never dies gives the essential point
/// `(eccentricity of x, +infinity)`, the only one, and last: the finite points come
/// first, in the order in which their components die.  The values are the raw
/// distances (no scaling); saddles and peaks are vertex indices (from the vertex
/// index map).  `superlevel_persistence_diagram()` of the distances of
/// `geodesic_distances()` gives the same points.
///
/// Each call builds the distance backend: for many base vertices use
/// `compute_vertex_persistence_diagrams()` or `visit_vertex_persistence_diagrams()`,
/// which build it once.
///
/// \tparam Graph a model of `VertexPointGraph` (plus `FaceListGraph` and
///         `HalfedgeListGraph` for the exact and heat backends).
/// \tparam NamedParameters a sequence of named parameters.
///
/// \param g the mesh.
/// \param x the base vertex.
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
/// \cgalNamedParamsEnd
///
/// \returns the diagram.
/// \throws std::invalid_argument as `geodesic_distances()`.
/// \throws std::runtime_error as `geodesic_distances()` (heat backend).
///
/// Complexity, for `n` vertices and `E` edges: the construction of the backend,
/// one distance query, the filtration order (with the default Dijkstra backend,
/// the settle order reversed when no two distances are equal; else a bucket
/// sort, expected O(n), O(n log n) at worst) and the union-find sweep,
/// O((n + E) log n) at worst.
template <typename Graph, typename CGAL_NP_TEMPLATE_PARAMETERS>
Persistence_diagram vertex_persistence_diagram(const Graph& g,
                                               typename boost::graph_traits<Graph>::vertex_descriptor x,
                                               const CGAL_NP_CLASS& np = parameters::default_values())
{
  internal::Base_vertex_pipeline<Graph, CGAL_NP_CLASS> pipeline(g, np);
  return pipeline.diagram(pipeline.index_of(x));
}

/// \ingroup PkgTopologicalSignatures3Ref
/// Computes the vector signature of a base vertex `x`: `signature_vector()` of
/// `vertex_persistence_diagram(g, x, np)`, with the same `np`.  Writes exactly `D`
/// values to `out`.  The named parameters of `signature_vector()` are checked
/// before any distance is computed (the diagrams of base vertices have
/// non-negative coordinates, so their points never make `signature_vector()` throw).
///
/// \tparam Graph a model of `VertexPointGraph` (plus `FaceListGraph` and
///         `HalfedgeListGraph` for the exact and heat backends).
/// \tparam OutputIterator an output iterator accepting `double`.
/// \tparam NamedParameters a sequence of named parameters.
///
/// \param g the mesh.
/// \param x the base vertex.
/// \param out receives the `D` values.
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
/// \cgalNamedParamsEnd
///
/// \returns `out` past the last value written.
/// \throws std::invalid_argument as `geodesic_distances()`, and as
///         `signature_vector()` on its named parameters.
/// \throws std::runtime_error as `geodesic_distances()` (heat backend).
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
