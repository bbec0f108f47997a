// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#include "Mesh_builder.h"

#include <cstdint>
#include <unordered_map>

namespace toposig {

// Euler::add_face finds an edge by walking around its vertex, so a vertex shared
// by k faces costs k^2, and CGAL's is_polygon_soup_a_polygon_mesh() keeps the
// edges in a std::set: here one hash map of the directed edges serves both the
// check and the linking (timings on the performance page).
std::optional<Mesh> oriented_manifold_mesh(const std::vector<Kernel::Point_3>& points,
                                           const std::vector<std::vector<std::size_t> >& faces)
{
  typedef Mesh::Halfedge_index Halfedge;
  Mesh mesh;
  std::size_t corner_count = 0;
  for (const auto& face : faces) corner_count += face.size();
  mesh.reserve(static_cast<Mesh::size_type>(points.size()), static_cast<Mesh::size_type>(corner_count / 2 + 1),
               static_cast<Mesh::size_type>(faces.size()));
  for (const auto& p : points) mesh.add_vertex(p);
  // The halfedge from a to b, once the edge exists (the edge of a and b made
  // by the face that met it first, as add_face makes it).
  std::unordered_map<std::uint64_t, Halfedge> edge_of;
  edge_of.reserve(corner_count);
  const auto key = [](std::size_t a, std::size_t b) { return (std::uint64_t(a) << 32) | std::uint64_t(b); };
  std::vector<Halfedge> around;
  for (const auto& face : faces) {
    const std::size_t n = face.size();
    around.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t a = face[i], b = face[(i + 1) % n];
      // A directed edge met before: the face that made the edge, or the one that
      // took its other side, went this way already.
      if (edge_of.count(key(a, b)) != 0) return std::nullopt;
      const auto found = edge_of.find(key(b, a));
      if (found != edge_of.end()) {
        around[i] = mesh.opposite(found->second);
        if (mesh.face(around[i]) != Mesh::null_face()) return std::nullopt;
      } else {
        around[i] = mesh.add_edge(Mesh::Vertex_index(static_cast<Mesh::size_type>(a)),
                                  Mesh::Vertex_index(static_cast<Mesh::size_type>(b)));
        mesh.set_face(mesh.opposite(around[i]), Mesh::null_face());
        edge_of.emplace(key(a, b), around[i]);
      }
    }
    const Mesh::Face_index f = mesh.add_face();
    mesh.set_halfedge(f, around[n - 1]);
    for (std::size_t i = 0; i < n; ++i) {
      mesh.set_face(around[i], f);
      mesh.set_next(around[i], around[(i + 1) % n]);
      mesh.set_halfedge(mesh.target(around[i]), around[i]);
    }
  }
  // Border halfedges: in a manifold surface each border vertex has one border
  // halfedge leaving it, which follows the border halfedge arriving there; a
  // border vertex keeps the arriving one as its halfedge (as add_face does).
  // Two leaving one vertex: sheets meet there.
  std::vector<Halfedge> border_leaving(points.size(), Mesh::null_halfedge());
  for (Halfedge h : mesh.halfedges())
    if (mesh.is_border(h)) {
      Halfedge& leaving = border_leaving[std::size_t(mesh.source(h))];
      if (leaving != Mesh::null_halfedge()) return std::nullopt;
      leaving = h;
    }
  std::vector<std::size_t> arriving(points.size(), 0);
  for (Halfedge h : mesh.halfedges()) {
    ++arriving[std::size_t(mesh.target(h))];
    if (mesh.is_border(h)) {
      mesh.set_next(h, border_leaving[std::size_t(mesh.target(h))]);
      mesh.set_halfedge(mesh.target(h), h);
    }
  }
  // Closed fans meeting at a vertex have no border there: the walk around the
  // vertex from its halfedge meets only the halfedges of one fan.
  for (Mesh::Vertex_index v : mesh.vertices()) {
    const std::size_t count = arriving[std::size_t(v)];
    if (count == 0) continue; // an isolated vertex
    const Halfedge start = mesh.halfedge(v);
    Halfedge h = start;
    std::size_t walked = 0;
    do {
      h = mesh.opposite(mesh.next(h));
      ++walked;
    } while (h != start && walked < count);
    if (h != start || walked != count) return std::nullopt;
  }
  return mesh;
}

} // namespace toposig
