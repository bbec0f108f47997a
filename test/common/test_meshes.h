// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef TOPOSIG_TEST_MESHES_H
#define TOPOSIG_TEST_MESHES_H

// What the Boost.Test executables on meshes share: the mesh type, the paths of
// the carried test meshes (TOPOSIG_TEST_DATA, set by test/CMakeLists.txt) and
// a reader that fails the test case when a file does not read.  Include it
// after <boost/test/...unit_test.hpp>.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <string>

namespace TS = CGAL::Topological_signatures_3;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;
typedef CGAL::Surface_mesh<Point> Mesh;
typedef Mesh::Vertex_index Vertex;

/// The path of a carried test mesh.
inline std::string data(const std::string& name) { return std::string(TOPOSIG_TEST_DATA) + "/" + name; }

inline Mesh read(const std::string& path)
{
  Mesh m;
  BOOST_REQUIRE_MESSAGE(CGAL::IO::read_polygon_mesh(path, m), "cannot read " << path);
  return m;
}

/// A flat unit square of three triangles split at e = (0.5, 0, 0), and a
/// zero-area triangle a-b-e on its edge a-b (collinear, with the opposite
/// orientation on that edge): a face with no normal among flat neighbours.
inline Mesh unit_square_with_sliver()
{
  Mesh m;
  const Vertex a = m.add_vertex(Point(0, 0, 0)), b = m.add_vertex(Point(1, 0, 0)), c = m.add_vertex(Point(1, 1, 0)),
               d = m.add_vertex(Point(0, 1, 0)), e = m.add_vertex(Point(0.5, 0, 0));
  m.add_face(a, e, c);
  m.add_face(e, b, c);
  m.add_face(a, c, d);
  m.add_face(a, b, e);
  return m;
}

#endif // TOPOSIG_TEST_MESHES_H
