// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef TOPOSIG_MESH_IO_H
#define TOPOSIG_MESH_IO_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <string>

namespace toposig {

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef CGAL::Surface_mesh<Kernel::Point_3> Mesh;

/// Reads an OFF, OBJ, PLY or STL file (chosen by extension) into a mesh whose
/// vertices keep the file's order.  Throws `Usage_error` with a message naming
/// the file and the problem.
Mesh read_mesh(const std::string& path);

/// Throws `Usage_error` unless the mesh has vertices and edges: on a point set
/// every diagram would be the single point (0, +inf), an answer to no question.
void require_vertices_and_edges(const Mesh& mesh, const std::string& path);

/// A mesh to draw: read, with vertices, edges and faces (throws Usage_error otherwise).
Mesh read_mesh_to_draw(const std::string& path);

/// The mesh carried with the package, used when no mesh is given.
std::string default_mesh_path();

} // namespace toposig

#endif // TOPOSIG_MESH_IO_H
