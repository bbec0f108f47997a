// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

// The command line's mesh builder (src/toposig/Mesh_builder.h) against CGAL:
// on random polygon soups it accepts exactly the soups that
// is_polygon_soup_a_polygon_mesh() accepts, and builds the mesh that
// Euler::add_face() builds, halfedge for halfedge.  Compiled into
// test_mesh_signatures, which defines the Boost.Test module.

#include <boost/test/unit_test.hpp>

#include "Mesh_builder.h"

#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/boost/graph/helpers.h>

#include <algorithm>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace {

typedef toposig::Mesh Built_mesh;
typedef std::vector<std::vector<std::size_t> > Soup;

std::vector<toposig::Kernel::Point_3> points_of(std::size_t n)
{
  std::vector<toposig::Kernel::Point_3> points;
  for (std::size_t i = 0; i < n; ++i) points.emplace_back(double(i), double(i * i % 7), double(i % 3));
  return points;
}

// CGAL's answer: the mesh of add_face, face by face, if the soup is a polygon mesh.
std::optional<Built_mesh> cgal_mesh(const std::vector<toposig::Kernel::Point_3>& points, const Soup& faces)
{
  if (!CGAL::Polygon_mesh_processing::is_polygon_soup_a_polygon_mesh(faces)) return std::nullopt;
  Built_mesh mesh;
  for (const auto& p : points) mesh.add_vertex(p);
  std::vector<Built_mesh::Vertex_index> corners;
  for (const auto& face : faces) {
    corners.clear();
    for (std::size_t v : face) corners.push_back(Built_mesh::Vertex_index(static_cast<Built_mesh::size_type>(v)));
    if (mesh.add_face(corners) == Built_mesh::null_face()) return std::nullopt;
  }
  return mesh;
}

// The number of places where two meshes of the same soup differ.
std::size_t differences(const Built_mesh& a, const Built_mesh& b)
{
  if (a.number_of_halfedges() != b.number_of_halfedges() || a.number_of_faces() != b.number_of_faces() ||
      a.number_of_vertices() != b.number_of_vertices())
    return 1;
  std::size_t count = 0;
  for (auto h : a.halfedges())
    count += a.target(h) != b.target(h) || a.next(h) != b.next(h) || a.prev(h) != b.prev(h) || a.face(h) != b.face(h);
  for (auto f : a.faces()) count += a.halfedge(f) != b.halfedge(f);
  for (auto v : a.vertices()) count += a.halfedge(v) != b.halfedge(v);
  return count;
}

std::string text(const Soup& faces)
{
  std::ostringstream out;
  for (const auto& face : faces) {
    out << "(";
    for (std::size_t i = 0; i < face.size(); ++i) out << (i ? " " : "") << face[i];
    out << ")";
  }
  return out.str();
}

struct Tally {
  std::size_t accepted = 0, refused = 0;
};

void compare(const Soup& faces, std::size_t vertex_count, Tally& tally)
{
  const auto points = points_of(vertex_count);
  const std::optional<Built_mesh> ours = toposig::oriented_manifold_mesh(points, faces);
  const std::optional<Built_mesh> theirs = cgal_mesh(points, faces);
  BOOST_REQUIRE_MESSAGE(ours.has_value() == theirs.has_value(),
                        "on " << text(faces) << " with " << vertex_count << " vertices, the builder "
                              << (ours ? "accepts" : "refuses") << " what CGAL " << (theirs ? "accepts" : "refuses"));
  if (!ours) {
    ++tally.refused;
    return;
  }
  ++tally.accepted;
  BOOST_REQUIRE_EQUAL(differences(*ours, *theirs), 0u);
  bool isolated = false;
  for (auto v : ours->vertices()) isolated = isolated || ours->is_isolated(v);
  if (!isolated) BOOST_REQUIRE(CGAL::is_valid_polygon_mesh(*ours));
}

// The triangles of a closed torus of n x m quads.
Soup torus(std::size_t n, std::size_t m)
{
  Soup faces;
  const auto at = [&](std::size_t i, std::size_t j) { return (i % n) * m + j % m; };
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < m; ++j) {
      faces.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
      faces.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
    }
  return faces;
}

} // namespace

BOOST_AUTO_TEST_SUITE(mesh_builder)

BOOST_AUTO_TEST_CASE(named_cases)
{
  Tally tally;
  compare({}, 3, tally);                                              // no faces: isolated vertices
  compare({{0, 1, 2}}, 4, tally);                                     // one triangle and an isolated vertex
  compare({{0, 1, 2}, {0, 2, 3}}, 4, tally);                          // two triangles
  BOOST_CHECK_EQUAL(tally.accepted, 3u);
  compare({{0, 1, 2}, {0, 3, 2}}, 4, tally);                          // opposite orientations
  compare({{0, 1, 2}, {1, 0, 3}, {0, 1, 4}}, 5, tally);               // an edge of 3 faces
  compare({{0, 1, 2}, {0, 3, 4}}, 5, tally);                          // a bowtie
  Soup two_tetrahedra = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}}; // closed fans meeting at vertex 0
  for (const auto& f : Soup{{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}}) {
    std::vector<std::size_t> g = f;
    for (auto& v : g) v = v == 0 ? 0 : v + 3;
    two_tetrahedra.push_back(g);
  }
  compare(two_tetrahedra, 7, tally);
  BOOST_CHECK_EQUAL(tally.refused, 4u);
}

// Random faces on a few vertices: mostly refused, with every kind of defect.
BOOST_AUTO_TEST_CASE(random_soups)
{
  std::mt19937 random(20261218);
  Tally tally;
  for (int trial = 0; trial < 40000; ++trial) {
    const std::size_t vertex_count = 3 + random() % 5, face_count = 1 + random() % 6;
    Soup faces;
    for (std::size_t f = 0; f < face_count; ++f) {
      std::vector<std::size_t> all(vertex_count);
      for (std::size_t v = 0; v < vertex_count; ++v) all[v] = v;
      std::shuffle(all.begin(), all.end(), random);
      all.resize(random() % 5 == 0 && vertex_count >= 4 ? 4 : 3);
      faces.push_back(all);
    }
    compare(faces, vertex_count, tally);
  }
  BOOST_TEST_MESSAGE("random soups: " << tally.accepted << " accepted, " << tally.refused << " refused");
  BOOST_CHECK_GT(tally.accepted, 1000u);
  BOOST_CHECK_GT(tally.refused, 1000u);
}

// Parts of a closed torus, some faces flipped or repeated, two copies glued at
// vertices: borders, pinched vertices, closed fans meeting, in any face order.
BOOST_AUTO_TEST_CASE(torus_pieces)
{
  std::mt19937 random(1812);
  std::uniform_real_distribution<double> uniform(0, 1);
  Tally tally;
  for (int trial = 0; trial < 20000; ++trial) {
    const std::size_t n = 3 + random() % 3, m = 3 + random() % 3, size = n * m;
    const double keep = trial % 3 == 0 ? 1 : 0.4 + 0.6 * uniform(random);
    Soup faces;
    for (int copy = 0; copy < 1 + trial % 2; ++copy)
      for (auto face : torus(n, m)) {
        if (uniform(random) > keep) continue;
        if (copy == 1)
          for (auto& v : face) v = v < 2 && trial % 4 == 1 ? v : v + size; // glued at vertices 0 and 1
        if (uniform(random) < 0.02) std::reverse(face.begin(), face.end());
        faces.push_back(face);
        if (uniform(random) < 0.005) faces.push_back(face);
      }
    std::shuffle(faces.begin(), faces.end(), random);
    compare(faces, 2 * size, tally);
  }
  BOOST_TEST_MESSAGE("torus pieces: " << tally.accepted << " accepted, " << tally.refused << " refused");
  BOOST_CHECK_GT(tally.accepted, 1000u);
  BOOST_CHECK_GT(tally.refused, 1000u);
}

BOOST_AUTO_TEST_SUITE_END()
