// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

// The signature of every vertex of a mesh, stored in a vertex property map,
// with the default Dijkstra backend; then the diagram of one vertex with the
// exact polyhedral geodesics.

#include <CGAL/Topological_signatures_3.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <iostream>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
namespace TS = CGAL::Topological_signatures_3;

// The mesh carried with the package: the build gives its absolute path, so that
// the program runs from any folder; otherwise it is looked for from examples/.
#ifndef TOPOSIG_EXAMPLE_MESH
#define TOPOSIG_EXAMPLE_MESH "data/hand.off"
#endif

int main(int argc, char** argv)
{
  const std::string path = argc > 1 ? argv[1] : TOPOSIG_EXAMPLE_MESH;
  Mesh mesh;
  if (!CGAL::IO::read_polygon_mesh(path, mesh) || mesh.is_empty()) {
    std::cerr << "cannot read a mesh from " << path << "\n";
    return 1;
  }

  // One signature of 10 components per vertex (log scaling on, the default).
  auto signatures = mesh.add_property_map<Mesh::Vertex_index, std::vector<double> >("v:signature").first;
  TS::compute_vertex_signatures(mesh, signatures, TS::parameters::signature_dimension(10));

  const Mesh::Vertex_index v0 = *mesh.vertices().begin();
  std::cout << mesh.number_of_vertices() << " signatures; vertex 0:";
  for (double s : signatures[v0]) std::cout << ' ' << s;
  std::cout << '\n';

  // The diagram of vertex 0 with exact geodesics: (birth, death), death inf for
  // the essential point (the eccentricity of the vertex).
  TS::Persistence_diagram diagram =
      TS::vertex_persistence_diagram(mesh, v0, TS::parameters::distance_backend(TS::Exact_geodesic_distance()));
  std::cout << "diagram of vertex 0 (exact geodesics), " << diagram.size() << " points:\n";
  for (const TS::Persistence_point& p : diagram)
    std::cout << "  (" << p.birth << ", " << p.death << ")  saddle " << static_cast<long long>(p.saddle)
              << ", peak " << p.peak << '\n';
  return 0;
}
