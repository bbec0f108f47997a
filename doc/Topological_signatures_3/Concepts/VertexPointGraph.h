/*!
\ingroup PkgTopologicalSignatures3Concepts
\cgalConcept

The concept `VertexPointGraph` describes the graph (mesh) type taken by the
functions that compute distances from a base vertex: `geodesic_distances()`,
`vertex_persistence_diagram()`, `vertex_signature()`,
`visit_vertex_persistence_diagrams()`, `compute_vertex_persistence_diagrams()` and
`compute_vertex_signatures()`.

It is a graph, in the sense of \cgal's Boost.Graph support (`boost::graph_traits`
specialized, `vertices(g)`, `edges(g)` and `out_edges(v, g)` usable as ranges, as
\cgal's graph types provide), whose vertices have points:

- `boost::graph_traits<G>` is specialized and `G` is a model of `VertexListGraph`,
  `IncidenceGraph` and `EdgeListGraph`; an edge is read in both directions (an
  undirected graph, or a directed one listing each edge both ways);
- a vertex point map: `get(CGAL::vertex_point, g)` is defined, with as value type
  a point of a \cgal kernel (its coordinates are read as `CGAL::to_double(p[0])`,
  `p[1]`, `p[2]`). The `vertex_point_map` named parameter replaces it, but the
  current implementation instantiates the internal map as the default even then,
  so it must exist;
- a vertex index map to `[0, num_vertices(g))`: the internal one, a map passed as
  `vertex_index_map`, or the one that `CGAL::get_initialized_vertex_index_map()`
  builds (for instance for a `Polyhedron_3` without vertex ids);
- at most \f$ 2^{32} - 2 \f$ vertices (the compact adjacency uses 32-bit indices;
  checked at run time, `std::invalid_argument`).

\cgalHeading{Additional Requirements of the Exact and Heat Backends}

With `distance_backend(Exact_geodesic_distance())` or
`distance_backend(Heat_method_distance<Mode>())`, `G` must also be a model of
`FaceListGraph` and `HalfedgeListGraph` (a triangle mesh in \cgal's sense), as
`CGAL::Surface_mesh_shortest_path` and
`CGAL::Heat_method_3::Surface_mesh_geodesic_distances_3` require. These
conditions are checked at run time, and `std::invalid_argument` is thrown when one
fails:
- every face is a triangle;
- no face has zero area (`Collinear_3` of the kernel on its three vertices);
- heat backend only: every vertex lies on a face.

The two Dijkstra backends read no face: any polygonal mesh will do.

\cgalHasModel `CGAL::Surface_mesh<Point_3>`
\cgalHasModel `CGAL::Polyhedron_3<Traits>`

`superlevel_persistence_diagram()` needs less: a model of `VertexListGraph` and
`IncidenceGraph` with a vertex index map, no points (a `boost::adjacency_list`
with `vecS` vertices will do).

\sa `geodesic_distances()`
\sa `DistanceBackend`
*/
class VertexPointGraph
{
public:
  /// \name Types
  /// @{

  /// `boost::graph_traits<VertexPointGraph>::vertex_descriptor`: the type of the
  /// base vertices, of the keys of the vertex property maps, and of the elements of
  /// the `base_vertices` range.
  typedef unspecified_type vertex_descriptor;

  /// `boost::graph_traits<VertexPointGraph>::edge_descriptor`: the key type of
  /// the `edge_weight_map` named parameter.
  typedef unspecified_type edge_descriptor;

  /// @}
};
