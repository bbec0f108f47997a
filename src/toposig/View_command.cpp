// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

// `toposig view`: one self-contained HTML page to explore a mesh's geodesic
// fields, persistence diagrams and signatures in a browser.

#include "Base_vertex_job.h"
#include "Commands.h"
#include "Label_files.h"
#include "Mesh_io.h"
#include "Options.h"
#include "Output_file.h"
#include "Page_data.h"
#include "Text_input.h"
#include "View_assets.h"

#include <CGAL/Topological_signatures_3.h>
#include <CGAL/Topological_signatures_3/internal/euclidean_length.h>

#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace toposig {

namespace TS = CGAL::Topological_signatures_3;

namespace {

struct View_options
{
  Mesh_argument mesh;
  std::string output, distance = "dijkstra", labels, map, target;
  long long dim = static_cast<long long>(TS::default_signature_dimension), vertex = 0, threads = 0;
  bool no_log = false, ecc = false, quiet = false;
};

std::string file_name(const std::string& path) { return path.substr(path.find_last_of('/') + 1); }

/// The triangles of the faces, a polygon as a fan from its first vertex, and
/// the face of each triangle.
void triangulate(const Mesh& mesh, Little_endian_bytes& triangles, std::vector<std::size_t>& face_of_triangle)
{
  for (Mesh::Face_index f : mesh.faces()) {
    std::vector<std::uint32_t> corners;
    for (Mesh::Vertex_index v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
      corners.push_back(static_cast<std::uint32_t>(v));
    for (std::size_t k = 1; k + 1 < corners.size(); ++k) {
      triangles.append_uint32(corners[0]);
      triangles.append_uint32(corners[k]);
      triangles.append_uint32(corners[k + 1]);
      face_of_triangle.push_back(static_cast<std::size_t>(f));
    }
  }
}

/// A mesh as the page draws and picks it: name, vertices, float32 positions,
/// triangles; with `edges`, the edges and their float64 lengths, the very
/// weights of the Dijkstra backend, so that the page's fields equal the tool's.
std::string shape_json(const Mesh& mesh, const std::string& name, bool edges,
                       std::vector<std::size_t>& face_of_triangle)
{
  Little_endian_bytes positions, triangles;
  for (Mesh::Vertex_index v : mesh.vertices())
    for (int c = 0; c < 3; ++c) positions.append_float32(static_cast<float>(mesh.point(v)[c]));
  triangulate(mesh, triangles, face_of_triangle);
  std::string json = "{\"name\":" + json_string(name) + ",\"vertices\":" + std::to_string(mesh.number_of_vertices()) +
                     ",\"positions\":\"" + positions.base64() + "\",\"triangles\":\"" + triangles.base64() + "\"";
  if (edges) {
    Little_endian_bytes ends, lengths;
    for (Mesh::Edge_index e : mesh.edges()) {
      const Mesh::Vertex_index a = mesh.vertex(e, 0), b = mesh.vertex(e, 1);
      ends.append_uint32(static_cast<std::uint32_t>(a));
      ends.append_uint32(static_cast<std::uint32_t>(b));
      lengths.append_float64(TS::internal::euclidean_length(mesh.point(a), mesh.point(b)));
    }
    json += ",\"edges\":\"" + ends.base64() + "\",\"edge_lengths\":\"" + lengths.base64() + "\"";
  }
  return json + "}";
}

/// A mesh to draw whose vertex indices fit the page's 32-bit arrays.
Mesh read_mesh_for_page(const std::string& path)
{
  Mesh mesh = read_mesh_to_draw(path);
  if (mesh.number_of_vertices() > std::numeric_limits<std::uint32_t>::max())
    throw Usage_error(path + " has too many vertices for a page");
  return mesh;
}

int run_view(const View_options& o)
{
  const auto& assets = view_assets();
  if (assets.count("three") == 0)
    // An error, not a usage error: the command line may be right, the build lacks it.
    throw std::runtime_error("this toposig was built without three.js: install libjs-three and rebuild to view");
  // The command line and the inputs are checked before the (long) computation.
  const std::string output_path = picture_output_path(o.output, ".html");
  const std::string path = o.mesh.path();
  const Base_vertex_job job(read_mesh_for_page(path), o.distance, static_cast<std::size_t>(o.threads), o.quiet);
  const Mesh& mesh = job.mesh;
  const std::size_t n = mesh.number_of_vertices();
  if (static_cast<unsigned long long>(o.vertex) >= n)
    throw Usage_error("--vertex " + std::to_string(o.vertex) + " is out of range: " + path + " has " +
                      std::to_string(n) + " vertices, 0 to " + std::to_string(n - 1));
  std::vector<std::size_t> labels;
  if (!o.labels.empty()) labels = read_face_labels(o.labels, mesh.number_of_faces());
  Mesh target;
  std::vector<std::size_t> image;
  if (!o.map.empty()) {
    target = read_mesh_for_page(o.target);
    image = read_vertex_map(o.map, n, target.number_of_vertices());
  }
  Output_file output(output_path); // before the computation: an unwritable output fails at once

  // Every vertex's diagram, and its signature from it, as `toposig signatures` does.
  std::vector<TS::Persistence_diagram> diagrams(n);
  auto diagram_map = boost::make_iterator_property_map(diagrams.begin(), get(boost::vertex_index, mesh));
  const auto signature_np = TS::parameters::signature_dimension(static_cast<std::size_t>(o.dim))
                                .use_log_scaling(!o.no_log)
                                .add_eccentricity_term(o.ecc);
  job.run_with_progress("toposig view", [&](const auto& np) {
    TS::compute_vertex_persistence_diagrams<CGAL::Parallel_if_available_tag>(mesh, diagram_map, np);
  });
  Little_endian_bytes signatures;
  for (const TS::Persistence_diagram& d : diagrams) {
    std::vector<double> s;
    TS::signature_vector(d, std::back_inserter(s), signature_np);
    for (double x : s) signatures.append_float64(x);
  }

  std::vector<std::size_t> face_of_triangle, target_faces;
  std::string data = "{\"format\":1,\"distance\":" + json_string(o.distance) + ",\"vertex\":" +
                     std::to_string(o.vertex) + ",\"mesh\":" +
                     shape_json(mesh, file_name(path), true, face_of_triangle);
  data += ",\"signature\":{\"dimension\":" + std::to_string(o.dim) + ",\"log_scaling\":" +
          (o.no_log ? "false" : "true") + ",\"eccentricity_term\":" + (o.ecc ? "true" : "false") +
          ",\"values\":\"" + signatures.base64() + "\"}";
  // The page computes the Dijkstra diagrams itself; those of the other
  // backends come with it.
  if (o.distance != "dijkstra") {
    Little_endian_bytes offsets, points;
    std::uint32_t count = 0;
    offsets.append_uint32(0);
    for (const TS::Persistence_diagram& d : diagrams) {
      for (const TS::Persistence_point& p : d) {
        points.append_float64(p.birth);
        points.append_float64(p.death);
      }
      count += static_cast<std::uint32_t>(d.size());
      offsets.append_uint32(count);
    }
    data += ",\"diagrams\":{\"offsets\":\"" + offsets.base64() + "\",\"points\":\"" + points.base64() + "\"}";
  }
  if (!labels.empty()) {
    Little_endian_bytes triangle_labels;
    for (std::size_t f : face_of_triangle) triangle_labels.append_uint32(static_cast<std::uint32_t>(labels[f]));
    data += ",\"labels\":\"" + triangle_labels.base64() + "\"";
  }
  if (!image.empty()) {
    Little_endian_bytes map;
    for (std::size_t t : image) map.append_uint32(static_cast<std::uint32_t>(t));
    std::string target_json = shape_json(target, file_name(o.target), false, target_faces);
    target_json.pop_back();
    data += ",\"target\":" + target_json + ",\"map\":\"" + map.base64() + "\"}";
  }
  data += "}";

  const std::string title = xml_escaped(file_name(path) + " - toposig view");
  const std::string empty;
  auto asset = [&](const char* name) -> const std::string* {
    const auto it = assets.find(name);
    return it == assets.end() ? &empty : &it->second;
  };
  output.stream() << fill_template(*asset("page"), {{"TITLE", &title},
                                                     {"STYLE", asset("style")},
                                                     {"DATA", &data},
                                                     {"THREE", asset("three")},
                                                     {"ORBIT_CONTROLS", asset("orbit_controls")},
                                                     {"VIEW", asset("view")}});
  output.commit();
  return 0;
}

} // namespace

Command add_view_command(CLI::App& toposig)
{
  CLI::App* app = add_command(
      toposig, "view", "an interactive page of the mesh, its diagrams and signatures (HTML)",
      "Computes every vertex's diagram and signature and writes one HTML file with everything inside (three.js, "
      "the mesh, the signatures), which works offline in any browser with WebGL. Click the surface to select a "
      "vertex: its geodesic field, persistence diagram and signature; shift-click for a second one and the "
      "distance of the two signatures; a slider grows the geodesic ball. #vertex=I at the end of the page's "
      "address selects vertex I. With --map and --target, the target mesh beside the mesh, coloured through "
      "the map.");
  auto o = std::make_shared<View_options>();
  o->mesh.add_to(app);
  add_value(app, "-o,--output", o->output, "the page")->type_name("PAGE.html")->required();
  add_integer(app, "--dim", o->dim, 1, 100000, "number of signature components")->type_name("D");
  add_distance(app, o->distance, {"dijkstra", "exact", "heat"},
               "dijkstra (the page computes each diagram), exact or heat (every diagram embedded)");
  app->add_flag("--no-log", o->no_log, "raw distances instead of the log(1 + t) scaling of the signatures");
  app->add_flag("--ecc", o->ecc, "first signature component: the (scaled) eccentricity; counts in D");
  add_value(app, "--labels", o->labels, "face labels, one per face and line, to colour the faces by")
      ->type_name("FACE_LABELS");
  CLI::Option* map = add_value(app, "--map", o->map, "a map of match: one --target vertex per line")->type_name("MAP");
  CLI::Option* target = add_value(app, "--target", o->target, "the target mesh of --map")->type_name("MESH2");
  map->needs(target);
  target->needs(map);
  add_integer(app, "--vertex", o->vertex, 0, std::numeric_limits<long long>::max(),
              "the vertex selected when the page opens")
      ->type_name("I");
  add_threads(app, o->threads);
  app->add_flag("--quiet", o->quiet, "no progress on standard error");
  return {app, [o] { return run_view(*o); }};
}

} // namespace toposig
