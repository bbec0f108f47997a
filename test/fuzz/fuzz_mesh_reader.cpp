// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

// libFuzzer target for the mesh readers of toposig, and for the signature of a
// vertex of whatever they accept: any input must give a mesh or a Usage_error,
// and a mesh must give a diagram or std::invalid_argument; never a crash, a
// sanitizer report or a hang.  The first byte picks the format (the readers are
// chosen by file extension), the rest is the file.

#include "Text_input.h"
#include "Mesh_io.h"
#include "fuzz_input_file.h"

#include <CGAL/Topological_signatures_3.h>
#include <CGAL/boost/graph/helpers.h>

#include <cstdint>
#include <cstdio>
#include <stdexcept>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  if (size == 0) return 0;
  static const char* extensions[] = {"off", "obj", "ply", "stl"};
  const std::string path = write_fuzz_input("toposig_fuzz", extensions[data[0] % 4], data + 1, size - 1);
  if (path.empty()) return 0;
  try {
    const toposig::Mesh mesh = toposig::read_mesh(path);
    // toposig links the halfedges itself (linear in the faces): they must make a
    // valid polygon mesh, which CGAL's check says of meshes without isolated vertices.
    bool isolated = false;
    for (auto v : mesh.vertices()) isolated = isolated || mesh.is_isolated(v);
    if (!isolated && !CGAL::is_valid_polygon_mesh(mesh)) __builtin_trap();
    if (mesh.number_of_vertices() > 0 && mesh.number_of_vertices() < 5000) {
      try {
        const auto diagram = CGAL::Topological_signatures_3::vertex_persistence_diagram(mesh, *mesh.vertices().begin());
        std::vector<double> signature;
        CGAL::Topological_signatures_3::signature_vector(diagram, std::back_inserter(signature));
      } catch (const std::invalid_argument&) {
      }
    }
  } catch (const toposig::Usage_error&) {
  }
  std::remove(path.c_str());
  return 0;
}
