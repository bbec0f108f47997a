// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

// What the example programs share: the mesh type, and reading the mesh named
// on the command line or, by default, the one carried with the package.

#ifndef TOPOSIG_EXAMPLE_MESH_H
#define TOPOSIG_EXAMPLE_MESH_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <iostream>
#include <string>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;

// The build gives the carried mesh's absolute path, so that the programs run
// from any folder; otherwise it is looked for from examples/.
#ifndef TOPOSIG_EXAMPLE_MESH
#define TOPOSIG_EXAMPLE_MESH "data/hand.off"
#endif

/// Reads `argv[1]` (the carried mesh without it) into `mesh`; false, with a
/// message, when it cannot be read or is empty.
inline bool read_example_mesh(int argc, char** argv, Mesh& mesh)
{
  const std::string path = argc > 1 ? argv[1] : TOPOSIG_EXAMPLE_MESH;
  if (!CGAL::IO::read_polygon_mesh(path, mesh) || mesh.is_empty()) {
    std::cerr << "cannot read a mesh from " << path << "\n";
    return false;
  }
  return true;
}

#endif // TOPOSIG_EXAMPLE_MESH_H
