// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

// `Base_vertex_persistence`: the distance backend built once, then one base
// vertex after another, with both its distances and its diagram from a single
// shortest-path computation.  Here: for a few vertices, the eccentricity, the
// most persistent hole and the vertex farthest away; the same loop serves for
// any per-vertex quantity that needs more than the diagram.
//
// usage: persistence_one_vertex_after_another [MESH [COUNT]]

#include <CGAL/Topological_signatures_3.h>

#include "example_mesh.h"

#include <algorithm>
#include <cstdlib>
#include <iostream>
#include <limits>
#include <vector>

namespace TS = CGAL::Topological_signatures_3;

int main(int argc, char** argv)
{
  Mesh mesh;
  if (!read_example_mesh(argc, argv, mesh)) return 1;
  const std::size_t count = std::min<std::size_t>(argc > 2 ? std::strtoul(argv[2], nullptr, 10) : 5,
                                                  mesh.number_of_vertices());

  // Built once: the compact adjacency and its edge lengths (Dijkstra backend).
  TS::Base_vertex_persistence<Mesh> persistence(mesh);
  std::vector<double> distances;
  const std::size_t step = mesh.number_of_vertices() / count;
  for (std::size_t k = 0; k < count; ++k) {
    const Mesh::Vertex_index x(static_cast<Mesh::size_type>(k * step));
    const TS::Persistence_diagram& diagram = persistence.diagram(x, distances);
    // The essential point is (eccentricity, inf); the finite points are holes
    // of the growing geodesic ball, born at radius `birth`, filled at `death`.
    double eccentricity = 0, longest = 0;
    for (const TS::Persistence_point& p : diagram) {
      if (p.is_essential()) eccentricity = p.birth;
      else longest = std::max(longest, p.death - p.birth);
    }
    std::size_t farthest = std::size_t(x); // among the vertices reached (+inf elsewhere)
    for (std::size_t v = 0; v < distances.size(); ++v)
      if (distances[v] != std::numeric_limits<double>::infinity() && distances[v] > distances[farthest]) farthest = v;
    std::cout << "vertex " << std::size_t(x) << ": " << diagram.size() << " points, eccentricity " << eccentricity
              << " (reached at vertex " << farthest << "), most persistent hole " << longest << '\n';
  }
  return 0;
}
