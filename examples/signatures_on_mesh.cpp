// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

// The signature of every vertex of a mesh, stored in a vertex property map,
// with the default Dijkstra backend; then the diagram of one vertex with the
// exact polyhedral geodesics.

#include <CGAL/Topological_signatures_3.h>

#include "example_mesh.h"

#include <iostream>
#include <vector>

namespace TS = CGAL::Topological_signatures_3;

int main(int argc, char** argv)
{
  Mesh mesh;
  if (!read_example_mesh(argc, argv, mesh)) return 1;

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
