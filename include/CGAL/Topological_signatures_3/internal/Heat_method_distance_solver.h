// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_TOPOLOGICAL_SIGNATURES_3_INTERNAL_HEAT_METHOD_DISTANCE_SOLVER_H
#define CGAL_TOPOLOGICAL_SIGNATURES_3_INTERNAL_HEAT_METHOD_DISTANCE_SOLVER_H

#include <CGAL/Topological_signatures_3/internal/connected_components.h>
#include <CGAL/Topological_signatures_3/internal/mesh_checks.h>
#include <CGAL/Topological_signatures_3/internal/vertices_by_index.h>

#include <CGAL/Heat_method_3/Surface_mesh_geodesic_distances_3.h>
#include <CGAL/boost/graph/iterator.h>

#include <boost/property_map/property_map.hpp>

#include <cmath>
#include <cstddef>
#include <limits>
#include <memory>
#include <vector>

namespace CGAL {
namespace Topological_signatures_3 {
namespace internal {

/// Heat-method distances from a vertex, through
/// `CGAL::Heat_method_3::Surface_mesh_geodesic_distances_3`, whose factorizations
/// are made once, in the constructor, and reused for every source.  The heat
/// method knows nothing of connected components: values outside the component
/// of the source are replaced by `+infinity`.
///
/// One object is not thread-safe, but its copies can run in other threads: a
/// copy shares the factorizations (CGAL's `Eigen_solver_traits` holds its
/// solver by shared pointer, and solving with a factorization only reads it)
/// and has its own right-hand sides and solutions.  In the intrinsic Delaunay
/// mode, CGAL's copy also keeps references into the original's intrinsic mesh,
/// so every copy holds the heat method first built (`m_origin`) alive: a copy
/// stays valid after the object it was copied from is gone.
template <typename TriangleMesh, typename Mode, typename VertexPointMap, typename VertexIndexMap>
class Heat_method_distance_solver
{
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;
  typedef CGAL::Heat_method_3::Surface_mesh_geodesic_distances_3<TriangleMesh, Mode, VertexPointMap> Heat_method;

  const TriangleMesh& m_mesh;
  VertexIndexMap m_vim;
  std::shared_ptr<const std::vector<vertex_descriptor> > m_vertex_of;
  std::shared_ptr<const std::vector<std::size_t> > m_component;
  std::shared_ptr<Heat_method> m_origin;      // built by the constructor, kept alive by every copy
  std::shared_ptr<Heat_method> m_heat_method; // this object's own: m_origin, or a copy

public:
  Heat_method_distance_solver(const TriangleMesh& tm, VertexPointMap vpm, VertexIndexMap vim)
    : m_mesh(tm), m_vim(vim)
  {
    check_nondegenerate_triangle_mesh(tm, vpm, "the heat method backend");
    std::vector<vertex_descriptor> vertex_of = vertices_by_index(tm, vim);
    for (vertex_descriptor v : vertex_of) {
      if (halfedge(v, tm) == boost::graph_traits<TriangleMesh>::null_halfedge())
        throw std::invalid_argument("the heat method backend needs every vertex on a face, and vertex " +
                                    std::to_string(get(vim, v)) +
                                    " is isolated (use the Dijkstra or exact backend, or remove it)");
    }
    std::vector<std::size_t> component;
    connected_component_labels(tm, vim, component);
    m_vertex_of = std::make_shared<const std::vector<vertex_descriptor> >(std::move(vertex_of));
    m_component = std::make_shared<const std::vector<std::size_t> >(std::move(component));
    if (num_faces(tm) > 0) m_origin = m_heat_method = std::make_shared<Heat_method>(tm, vpm);
  }

  Heat_method_distance_solver(const Heat_method_distance_solver& other)
    : m_mesh(other.m_mesh),
      m_vim(other.m_vim),
      m_vertex_of(other.m_vertex_of),
      m_component(other.m_component),
      m_origin(other.m_origin),
      m_heat_method(other.m_heat_method ? std::make_shared<Heat_method>(*other.m_heat_method) : nullptr)
  {}
  Heat_method_distance_solver& operator=(const Heat_method_distance_solver&) = delete;

  std::size_t number_of_vertices() const { return m_vertex_of->size(); }

  void operator()(std::size_t source, std::vector<double>& distances, std::vector<std::size_t>* = nullptr)
  {
    const double inf = std::numeric_limits<double>::infinity();
    const std::vector<std::size_t>& component = *m_component;
    distances.assign(component.size(), inf);
    m_heat_method->clear_sources();
    m_heat_method->add_source((*m_vertex_of)[source]);
    m_heat_method->estimate_geodesic_distances(boost::make_iterator_property_map(distances.begin(), m_vim));
    for (std::size_t i = 0; i < distances.size(); ++i) {
      if (component[i] != component[source])
        distances[i] = inf;
      else if (!std::isfinite(distances[i]) || distances[i] == (std::numeric_limits<double>::max)())
        // CGAL returns the largest double where its solution is NaN: the 0/0
        // gradient of a face whose three corners have exactly the same heat, as
        // the symmetric corners of a regular mesh can have.
        throw std::runtime_error("the heat method gave no distance at vertex " + std::to_string(i) +
                                 " (its solution is not a number there; a face with the same heat at its three "
                                 "corners, as on a symmetric mesh, makes it so): use the Dijkstra or exact backend");
      else if (distances[i] < 0)
        distances[i] = 0; // the method's small undershoot near the source
    }
    distances[source] = 0;
  }
};

} // namespace internal
} // namespace Topological_signatures_3
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIGNATURES_3_INTERNAL_HEAT_METHOD_DISTANCE_SOLVER_H
