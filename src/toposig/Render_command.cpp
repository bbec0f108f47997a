// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

// `toposig render`: a PNG picture of the mesh coloured by one component of the
// vertex signatures, by face labels, by position, or by position through a map.

#include "Commands.h"
#include "Distance_backend_names.h"
#include "Label_files.h"
#include "Mesh_io.h"
#include "Mesh_picture.h"
#include "Options.h"
#include "Output_file.h"
#include "Text_input.h"

#include <CGAL/Topological_signatures_3.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace toposig {

namespace TS = CGAL::Topological_signatures_3;

namespace {

struct Render_options
{
  Mesh_argument mesh;
  long long color_by = 0, dim = static_cast<long long>(TS::default_signature_dimension);
  std::string distance = "dijkstra", view = "0,0,-1", size = "600,600", output, labels, map, target;
  bool no_log = false, edges = false, position = false;
};

/// Splits "a,b,c" at the commas, checking there are `count` parts.
std::vector<std::string> split(const std::string& text, std::size_t count, const std::string& what)
{
  std::vector<std::string> parts(1);
  for (char c : text) {
    if (c == ',')
      parts.emplace_back();
    else
      parts.back() += c;
  }
  if (parts.size() != count)
    throw Usage_error(what + " takes " + std::to_string(count) + " comma-separated values, not \"" + text + "\"");
  return parts;
}

Kernel::Vector_3 parse_view(const std::string& text)
{
  const std::vector<std::string> parts = split(text, 3, "--view");
  double c[3];
  for (int i = 0; i < 3; ++i) {
    std::size_t used = 0;
    try {
      c[i] = std::stod(parts[i], &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != parts[i].size() || !std::isfinite(c[i]))
      throw Usage_error("--view: \"" + parts[i] + "\" is not a number");
  }
  // Only the direction matters: scaled by its largest component first, so that
  // the squared length neither overflows (1e308) nor underflows (1e-200).
  const double scale = std::max({std::abs(c[0]), std::abs(c[1]), std::abs(c[2])});
  if (!(scale > 0)) throw Usage_error("--view must be a nonzero direction, not \"" + text + "\"");
  return Kernel::Vector_3(c[0] / scale, c[1] / scale, c[2] / scale);
}

int run_render(const Render_options& o)
{
  if (!can_write_png())
    // An error, not a usage error: the command line may be right, the build lacks it.
    throw std::runtime_error("this toposig was built without cairo: install libcairo2-dev and rebuild to render");
  // The command line is checked before the (long) computation.
  const std::string output_path = picture_output_path(o.output, ".png");
  const std::string& distance = o.distance;
  const long long dim = o.dim, color_by = o.color_by;
  if (color_by >= dim)
    throw Usage_error("--color-by " + std::to_string(color_by) + " is out of range: the signatures have " +
                      std::to_string(dim) + " components, 0 to " + std::to_string(dim - 1));
  const bool use_log = !o.no_log;
  const Kernel::Vector_3 view = parse_view(o.view);
  int size[2] = {600, 600};
  const std::vector<std::string> parts = split(o.size, 2, "--size");
  for (int i = 0; i < 2; ++i) {
    const long long s = parse_integer(parts[i], "--size");
    // Below 200 pixels the colour bar and the title leave no room for the mesh.
    if (s < 200 || s > 8192) throw Usage_error("--size must be between 200 and 8192 pixels, not " + parts[i]);
    size[i] = static_cast<int>(s);
  }

  const std::string path = o.mesh.path();
  const Mesh mesh = read_mesh_to_draw(path);
  Output_file output(output_path); // before the computation: an unwritable output fails at once

  auto file_name = [](const std::string& p) { return p.substr(p.find_last_of('/') + 1); };
  const std::string name = file_name(path);
  Mesh_colouring colouring;
  std::string title;
  if (!o.labels.empty()) {
    colouring = label_colouring(read_face_labels(o.labels, mesh.number_of_faces()));
    title = name + ", face labels of " + file_name(o.labels);
  } else if (o.position) {
    colouring = position_colouring(mesh);
    title = name + ", coloured by position";
  } else if (!o.map.empty()) {
    const Mesh target = read_mesh(o.target);
    const std::vector<std::size_t> image = read_vertex_map(o.map, mesh.number_of_vertices(), target.number_of_vertices());
    const Mesh_colouring on_target = position_colouring(target);
    for (std::size_t v = 0; v < image.size(); ++v) colouring.vertex.push_back(on_target.vertex[image[v]]);
    title = name + ", coloured by the position of its image on " + file_name(o.target);
  } else {
    std::vector<std::vector<double> > signatures(mesh.number_of_vertices());
    auto signature_map = boost::make_iterator_property_map(signatures.begin(), get(boost::vertex_index, mesh));
    auto np = TS::parameters::signature_dimension(static_cast<std::size_t>(dim)).use_log_scaling(use_log);
    with_distance_backend(distance, [&](auto backend) {
      TS::compute_vertex_signatures<CGAL::Parallel_if_available_tag>(mesh, signature_map, np.distance_backend(backend));
    });
    std::vector<double> value(mesh.number_of_vertices());
    for (auto v : mesh.vertices()) value[v] = signatures[v][static_cast<std::size_t>(color_by)];
    const std::string component = "s" + std::to_string(color_by);
    colouring = viridis_colouring(value, component);
    title = name + ", signature component " + component + " (" + distance + (use_log ? ", log(1 + t))" : ", raw)");
  }
  write_mesh_png(output.stream(), mesh, colouring, view, size[0], size[1], o.edges, title);
  output.commit();
  return 0;
}

} // namespace

Command add_render_command(CLI::App& toposig)
{
  CLI::App* app =
      add_command(toposig, "render", "the mesh coloured by a signature component, as a PNG picture",
                  "Computes the signature of every vertex and draws the mesh coloured by component K (viridis over "
                  "its minimum..maximum, with a colour bar), shaded by the face normals, in an orthographic view of "
                  "the whole mesh. --labels, --position and --map colour it otherwise, with no signature computed.");
  auto o = std::make_shared<Render_options>();
  o->mesh.add_to(app);
  CLI::Option* color_by = add_integer(app, "--color-by", o->color_by, 0, std::numeric_limits<long long>::max(),
                                      "the component that colours the mesh")
                              ->type_name("K");
  CLI::Option* labels = add_value(app, "--labels", o->labels, "colour the faces by these labels, one per face and line")
                            ->type_name("FACE_LABELS");
  CLI::Option* position =
      app->add_flag("--position", o->position, "colour by position: x, y, z as red, green, blue over the bounding box");
  CLI::Option* map = add_value(app, "--map", o->map,
                               "colour each vertex by the --position colour of its image on --target (a map of "
                               "match: one target vertex per line)")
                         ->type_name("MAP");
  CLI::Option* target = add_value(app, "--target", o->target, "the target mesh of --map")->type_name("MESH2");
  map->needs(target);
  target->needs(map);
  labels->excludes(position)->excludes(map)->excludes(color_by);
  position->excludes(map)->excludes(color_by);
  map->excludes(color_by);
  add_integer(app, "--dim", o->dim, 1, 100000, "number of components computed")->type_name("D");
  add_distance(app, o->distance, {"dijkstra", "exact", "heat"}, "dijkstra, exact or heat");
  app->add_flag("--no-log", o->no_log, "raw distances instead of the log(1 + t) scaling");
  add_value(app, "--view", o->view, "the viewing direction, from the eye into the scene (0,0,-1: down the z axis)")
      ->type_name("x,y,z")
      ->capture_default_str();
  add_value(app, "--size", o->size, "picture size in pixels, each from 200 to 8192")
      ->type_name("W,H")
      ->capture_default_str();
  app->add_flag("--edges", o->edges, "draw the mesh edges as thin lines");
  add_value(app, "-o,--output", o->output, "the output picture")->type_name("FILE.png");
  return {app, [o] { return run_render(*o); }};
}

} // namespace toposig
