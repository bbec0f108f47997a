/*!
\ingroup PkgTopologicalSignatures3Concepts
\cgalConcept

The concept `PersistenceDiagramVisitor` describes the callable taken by
`visit_vertex_persistence_diagrams()`: it receives, for each base vertex, the
vertex and its persistence diagram. With `CGAL::Sequential_tag` (the default) the
calls are made from the calling thread, in an order fixed by the mesh and the
`base_vertices` range (all vertices by default), but not that range's order: the
default Dijkstra backend computes nearby base vertices together and visits them one
after another (the other backends follow the range); use the vertex argument, not
the call count, to know which vertex a diagram belongs to. With `CGAL::Parallel_tag` they are made concurrently from several threads, in no
given order, and the visitor must synchronize what it shares.

The visitor is taken by value (copied); to keep its state in the caller's
object, pass a lambda that captures by reference, or `std::ref(visitor)`. An
exception thrown by the visitor leaves the function.

\cgalHasModel Any lambda or function object with a matching call operator.

\sa `visit_vertex_persistence_diagrams()`
*/
class PersistenceDiagramVisitor
{
public:
  /// \name Operations
  /// @{

  /// Called once per base vertex `v` with its diagram `d` (as
  /// `vertex_persistence_diagram()` computes it). `d` is a work array of the
  /// function, reused for the next base vertex: it is valid only during the call;
  /// copy it to keep it. With `CGAL::Parallel_tag`, each thread has its own buffer.
The return value is ignored.
  void operator()(boost::graph_traits<VertexPointGraph>::vertex_descriptor v,
                  const CGAL::Topological_signatures_3::Persistence_diagram& d);

  /// @}
};
