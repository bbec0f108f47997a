// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

// Loop-subdivides a triangle mesh LEVELS times (about four times the vertices
// each) and writes it as OFF: the large meshes of the scaling benchmark.
//
// usage: subdivide_mesh MESH LEVELS OUT.off

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/subdivision_method_3.h>

#include <cstdlib>
#include <iostream>

typedef CGAL::Surface_mesh<CGAL::Exact_predicates_inexact_constructions_kernel::Point_3> Mesh;

int main(int argc, char** argv)
{
  if (argc != 4) {
    std::cerr << "usage: subdivide_mesh MESH LEVELS OUT.off\n";
    return 2;
  }
  Mesh mesh;
  const int levels = std::atoi(argv[2]);
  if (!CGAL::IO::read_polygon_mesh(argv[1], mesh) || !CGAL::is_triangle_mesh(mesh) || levels < 0) {
    std::cerr << "subdivide_mesh: " << argv[1] << " is not a readable triangle mesh, or LEVELS is negative\n";
    return 2;
  }
  CGAL::Subdivision_method_3::Loop_subdivision(mesh, CGAL::parameters::number_of_iterations(levels));
  if (!CGAL::IO::write_polygon_mesh(argv[3], mesh, CGAL::parameters::stream_precision(17))) {
    std::cerr << "subdivide_mesh: cannot write " << argv[3] << '\n';
    return 2;
  }
  std::cout << mesh.number_of_vertices() << " vertices, " << mesh.number_of_faces() << " faces\n";
  return 0;
}
