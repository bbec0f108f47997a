/*!
\ingroup PkgTopologicalSignatures3Concepts
\cgalConcept

The concept `DistanceBackend` describes the value of the `distance_backend` named
parameter: an empty tag that selects how the distance function \f$ f_x \f$ of a
base vertex `x` is computed.

A mesh function (`geodesic_distances()`, `vertex_persistence_diagram()`,
`vertex_signature()`, `visit_vertex_persistence_diagrams()`,
`compute_vertex_persistence_diagrams()`, `compute_vertex_signatures()`) maps the
tag to a solver, which it builds once per call and reuses for every base vertex:

- <b>Construction, once per call (per thread with `CGAL::Parallel_tag`)</b>, from
  the graph, its vertex point map, its vertex index map, the named parameters and
  the compact adjacency of the mesh (by vertex index; for the Dijkstra backends
  with the edge weights, checked finite and non-negative; the others measure the
  surface themselves and ignore `edge_weight_map`). The solver checks the
  rest of the input and throws `std::invalid_argument` for what it cannot take
  (exact and heat: a face that is not a triangle or has zero area; heat: a vertex
  on no face), and makes its one-time set-up (`Boost_dijkstra_distance`: the edge
  lengths; heat: the sparse factorizations).
- <b>Query, once per base vertex</b>: given the index `i` of the source, the
  distance to every vertex, as an array indexed by vertex index; 0 at the source;
  `+infinity` for the vertices that the source does not reach (other connected
  components). All finite values are non-negative.
  The two Dijkstra backends also give the vertices in the order in which they
  settle them (increasing distance), from which the filtration order is obtained
  without a sort.

The solvers are internal classes, and the set of models is closed: the tag is
mapped to its solver by `internal::Distance_solver_selector`, which is specialized
for the four tags below only. A user type cannot be a model without code in the
internal namespace. A solver is not thread-safe: each call of a function of the
package builds its own, and with `CGAL::Parallel_tag` each thread builds one.

\cgalHasModel `CGAL::Topological_signatures_3::Dijkstra_distance`
\cgalHasModel `CGAL::Topological_signatures_3::Boost_dijkstra_distance`
\cgalHasModel `CGAL::Topological_signatures_3::Exact_geodesic_distance`
\cgalHasModel `CGAL::Topological_signatures_3::Heat_method_distance<Mode>`

\sa `geodesic_distances()`
\sa `VertexPointGraph`
*/
class DistanceBackend
{
public:
  /// \name Creation
  /// @{

  /// Default constructor: the tags are empty, and only their type matters.
  DistanceBackend();

  /// @}
};
