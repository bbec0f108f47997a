// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_TOPOLOGICAL_SIGNATURES_3_INTERNAL_EXACT_GEODESIC_DISTANCE_SOLVER_H
#define CGAL_TOPOLOGICAL_SIGNATURES_3_INTERNAL_EXACT_GEODESIC_DISTANCE_SOLVER_H

#include <CGAL/Topological_signatures_3/internal/mesh_checks.h>
#include <CGAL/Topological_signatures_3/internal/vertices_by_index.h>

#include <CGAL/Kernel_traits.h>
#include <CGAL/Surface_mesh_shortest_path.h>
#include <CGAL/boost/graph/iterator.h>

#include <cstddef>
#include <limits>
#include <memory>
#include <vector>

namespace CGAL {
namespace Topological_signatures_3 {
namespace internal {

/// Exact polyhedral geodesic distances from a vertex, through
/// `CGAL::Surface_mesh_shortest_path`.  Not thread-safe: one solver per thread.
template <typename TriangleMesh, typename VertexPointMap, typename VertexIndexMap,
          typename HalfedgeIndexMap, typename FaceIndexMap>
class Exact_geodesic_distance_solver
{
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;
  typedef typename CGAL::Kernel_traits<typename boost::property_traits<VertexPointMap>::value_type>::Kernel Kernel;
  typedef CGAL::Surface_mesh_shortest_path_traits<Kernel, TriangleMesh> Traits;
  typedef CGAL::Surface_mesh_shortest_path<Traits, VertexIndexMap, HalfedgeIndexMap, FaceIndexMap, VertexPointMap>
      Shortest_path;

  const TriangleMesh& m_mesh;
  VertexIndexMap m_vim;
  std::vector<vertex_descriptor> m_vertex_of;
  std::unique_ptr<Shortest_path> m_shortest_path;

public:
  Exact_geodesic_distance_solver(const TriangleMesh& tm, VertexPointMap vpm, VertexIndexMap vim,
                                 HalfedgeIndexMap him, FaceIndexMap fim)
    : m_mesh(tm), m_vim(vim), m_vertex_of(vertices_by_index(tm, vim))
  {
    check_nondegenerate_triangle_mesh(tm, vpm, "the exact geodesic backend");
    m_shortest_path.reset(new Shortest_path(tm, vim, him, fim, vpm));
  }

  std::size_t number_of_vertices() const { return m_vertex_of.size(); }

  void operator()(std::size_t source, std::vector<double>& distances, std::vector<std::size_t>* = nullptr)
  {
    const double inf = std::numeric_limits<double>::infinity();
    distances.assign(m_vertex_of.size(), inf);
    const vertex_descriptor s = m_vertex_of[source];
    // A vertex on no face is a component of its own; the shortest-path structure
    // cannot take it as a source.
    if (halfedge(s, m_mesh) == boost::graph_traits<TriangleMesh>::null_halfedge()) {
      distances[source] = 0;
      return;
    }
    m_shortest_path->clear();
    m_shortest_path->add_source_point(s);
    m_shortest_path->build_sequence_tree();
    for (std::size_t i = 0; i < m_vertex_of.size(); ++i) {
      const double d = CGAL::to_double(m_shortest_path->shortest_distance_to_source_points(m_vertex_of[i]).first);
      distances[i] = d < 0 ? inf : d; // negative: not reached (another component)
    }
    distances[source] = 0;
  }
};

} // namespace internal
} // namespace Topological_signatures_3
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIGNATURES_3_INTERNAL_EXACT_GEODESIC_DISTANCE_SOLVER_H
