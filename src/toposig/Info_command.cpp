// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

// `toposig info`: what a mesh is made of, and what the signature computation
// will do with it.

#include "Commands.h"
#include "Mesh_io.h"
#include "Options.h"
#include "Text_input.h"

#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Topological_signatures_3/internal/connected_components.h>
#include <CGAL/Topological_signatures_3/internal/euclidean_length.h>
#include <CGAL/Topological_signatures_3/internal/mesh_checks.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <memory>
#include <numeric>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace toposig {

namespace {

namespace TS = CGAL::Topological_signatures_3;

// The largest components listed one by one; the others are only counted.
const std::size_t listed_components = 5;

struct Component
{
  std::size_t vertices = 0, edges = 0, faces = 0, boundary_loops = 0;
  long long euler() const
  {
    return static_cast<long long>(vertices) - static_cast<long long>(edges) + static_cast<long long>(faces);
  }
};

/// "(2 - chi - b)/2", or the reason it is not a genus.
std::string genus_of(const Component& c)
{
  if (c.faces == 0) return c.edges == 0 ? "none (an isolated vertex)" : "none (no faces)";
  const long long twice = 2 - c.euler() - static_cast<long long>(c.boundary_loops);
  if (twice < 0 || twice % 2 != 0) return "not defined (2 - chi - b = " + std::to_string(twice) + ", not a surface)";
  return std::to_string(twice / 2);
}

int run_info(const std::string& path)
{
  const Mesh mesh = read_mesh(path);
  const Kernel::Collinear_3 collinear;

  const std::size_t nv = mesh.number_of_vertices();
  std::size_t zero_length_edges = 0;
  double total_length = 0, shortest_edge = std::numeric_limits<double>::infinity(), longest_edge = 0;
  for (auto e : mesh.edges()) {
    const auto h = mesh.halfedge(e);
    const double length = TS::internal::euclidean_length(mesh.point(mesh.source(h)), mesh.point(mesh.target(h)));
    total_length += length;
    if (length > 0) shortest_edge = (std::min)(shortest_edge, length);
    longest_edge = (std::max)(longest_edge, length);
    if (mesh.point(mesh.source(h)) == mesh.point(mesh.target(h))) ++zero_length_edges;
  }

  // Components numbered by decreasing size (then by smallest vertex), so that
  // "component 0" is the largest whatever the file order.
  // Components as the distances see them, through the edges (an isolated
  // vertex is a component of its own).
  std::vector<std::size_t> component_of;
  std::vector<Component> components(
      TS::internal::connected_component_labels(mesh, get(boost::vertex_index, mesh), component_of));
  for (std::size_t i = 0; i < nv; ++i) ++components[component_of[i]].vertices;
  std::vector<std::size_t> order(components.size());
  std::iota(order.begin(), order.end(), std::size_t(0));
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return components[a].vertices > components[b].vertices; });
  std::vector<std::size_t> rank(components.size());
  for (std::size_t k = 0; k < order.size(); ++k) rank[order[k]] = k;
  {
    std::vector<Component> sorted(components.size());
    for (std::size_t k = 0; k < order.size(); ++k) sorted[k] = components[order[k]];
    components.swap(sorted);
    for (std::size_t& c : component_of) c = rank[c];
  }

  for (auto e : mesh.edges()) ++components[component_of[std::size_t(mesh.source(mesh.halfedge(e)))]].edges;
  std::size_t non_triangles = 0, degenerate_faces = 0, largest_degree = 0;
  for (auto f : mesh.faces()) {
    const auto h = mesh.halfedge(f);
    ++components[component_of[std::size_t(mesh.target(h))]].faces;
    const std::size_t degree = mesh.degree(f);
    largest_degree = (std::max)(largest_degree, degree);
    if (degree != 3) {
      ++non_triangles;
      continue;
    }
    // Zero area, by the same exact predicate as the exact and heat backends.
    if (collinear(mesh.point(mesh.source(h)), mesh.point(mesh.target(h)), mesh.point(mesh.target(mesh.next(h)))))
      ++degenerate_faces;
  }

  // Boundary loops: each border halfedge belongs to exactly one cycle of next().
  std::vector<bool> seen(mesh.number_of_halfedges(), false);
  std::size_t boundary_loops = 0;
  for (auto h : mesh.halfedges()) {
    if (!mesh.is_border(h) || seen[std::size_t(h)]) continue;
    ++boundary_loops;
    ++components[component_of[std::size_t(mesh.target(h))]].boundary_loops;
    for (auto g = h; !seen[std::size_t(g)]; g = mesh.next(g)) seen[std::size_t(g)] = true;
  }

  // (No count of non-manifold vertices: read_mesh() refuses a mesh that has one.)
  std::size_t isolated = 0;
  for (auto v : mesh.vertices()) isolated += mesh.is_isolated(v);

  const long long chi = static_cast<long long>(nv) - static_cast<long long>(mesh.number_of_edges()) +
                        static_cast<long long>(mesh.number_of_faces());
  std::ostream& out = std::cout;
  out << "mesh: " << path << '\n';
  out << "vertices: " << nv << '\n';
  out << "edges: " << mesh.number_of_edges() << '\n';
  out << "faces: " << mesh.number_of_faces();
  if (mesh.number_of_faces() == 0) out << '\n';
  else if (non_triangles == 0) out << " (all triangles)\n";
  else out << " (" << non_triangles << " not triangles, up to " << largest_degree << " sides)\n";
  out << "connected components: " << components.size();
  if (components.size() > 1) {
    out << " (vertices in the largest:";
    for (std::size_t k = 0; k < (std::min)(components.size(), listed_components); ++k)
      out << ' ' << components[k].vertices;
    if (components.size() > listed_components) out << " ...";
    out << ')';
  }
  out << '\n';
  out << "boundary loops: " << boundary_loops << '\n';
  out << "Euler characteristic: " << chi << '\n';
  if (components.empty()) {
    out << "genus: not defined (empty mesh)\n";
  } else if (components.size() == 1 && boundary_loops == 0) {
    out << "genus: " << genus_of(components[0]) << '\n';
  } else {
    out << "genus: not defined for the mesh as a whole ("
        << (components.size() > 1 ? counted(components.size(), "component", "components")
                                  : std::string("boundary present"))
        << "); per component, (2 - chi - b)/2 with b boundary loops:\n";
    for (std::size_t k = 0; k < (std::min)(components.size(), listed_components); ++k) {
      const Component& c = components[k];
      out << "  component " << k << ": " << counted(c.vertices, "vertex", "vertices") << ", "
          << counted(c.edges, "edge", "edges") << ", " << counted(c.faces, "face", "faces")
          << ", b = " << c.boundary_loops << ", chi = " << c.euler() << ", genus " << genus_of(c) << '\n';
    }
    if (components.size() > listed_components)
      out << "  ... and " << counted(components.size() - listed_components, "smaller component", "smaller components")
          << '\n';
  }
  out << "isolated vertices: " << isolated << '\n';
  out << "degenerate faces: " << degenerate_faces << " (zero-area triangles)\n";
  out << "zero-length edges: " << zero_length_edges << '\n';
  if (nv > 0) {
    const CGAL::Bbox_3 box = CGAL::Polygon_mesh_processing::bbox(mesh);
    out << "bounding box: [" << box.xmin() << ", " << box.xmax() << "] x [" << box.ymin() << ", " << box.ymax()
        << "] x [" << box.zmin() << ", " << box.zmax() << "]\n";
  }
  if (mesh.number_of_edges() > 0) out << "mean edge length: " << total_length / double(mesh.number_of_edges()) << '\n';

  // What `signatures` and `diagrams` will make of it: the same conditions as
  // the backends check, said before anything is computed.
  out << "what the signature computation will do:\n";
  if (nv == 0) {
    out << "  no vertex: every command refuses the mesh\n";
    return 0;
  }
  if (mesh.number_of_edges() == 0) {
    out << "  no edges (a point set): signatures, diagrams and stability refuse the mesh\n";
    return 0;
  }
  // Each defect and what the backends do about it (the checks they make).
  const std::pair<bool, std::string> remarks[] = {
      {non_triangles > 0,
       "polygonal faces: dijkstra and boost-dijkstra ok, exact and heat refuse (they need triangles)"},
      {degenerate_faces > 0, "degenerate faces: dijkstra and boost-dijkstra ok, exact and heat refuse"},
      {shortest_edge < TS::internal::shortest_surface_edge || longest_edge > TS::internal::longest_surface_edge,
       "edge lengths outside [1e-60, 1e60]: dijkstra and boost-dijkstra ok, exact and heat refuse (rescale the mesh)"},
      {components.size() > 1, std::to_string(components.size()) +
                                  " components: each diagram describes the component of its base vertex (distances "
                                  "are +inf elsewhere)"},
      {isolated > 0, "isolated vertices: as base vertices they see no other vertex; heat refuses the mesh (it needs "
                     "every vertex on a face)"},
      {boundary_loops > 0, "boundary: allowed by every backend; distances go around the boundary, not across it"},
      {zero_length_edges > 0, "zero-length edges: their ends are at the same distance from every base vertex (ties)"},
  };
  bool any = false;
  for (const auto& r : remarks)
    if (r.first) {
      out << "  " << r.second << '\n';
      any = true;
    }
  if (!any)
    out << "  a closed connected triangle mesh: every backend (dijkstra, exact, heat, boost-dijkstra) accepts it\n"
           "  (heat can still fail where its solution is flat, as on small symmetric meshes)\n";
  return 0;
}

} // namespace

Command add_info_command(CLI::App& toposig)
{
  CLI::App* app =
      add_command(toposig, "info", "what a mesh is made of (components, boundary, genus, defects)",
                  "Counts of vertices, edges and faces, connected components, boundary loops, Euler characteristic "
                  "and genus, isolated vertices, degenerate faces, zero-length edges, bounding box, mean edge length; "
                  "then what the signature computation will do with the mesh.  A mesh that is not a manifold surface "
                  "is refused when it is read, as by every command.");
  auto mesh = std::make_shared<Mesh_argument>();
  mesh->add_to(app);
  return {app, [mesh] { return run_info(mesh->path()); }};
}

} // namespace toposig
