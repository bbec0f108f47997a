// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

// `toposig render`: a PNG picture of the mesh coloured by one component of the
// vertex signatures, drawn with cairo (orthographic view, painter's algorithm).

#include "Commands.h"
#include "Options.h"

#include <CGAL/Topological_signatures_3/signature_vector.h>

#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace toposig {
namespace {

struct Render_options
{
  Mesh_argument mesh;
  long long color_by = 0, dim = static_cast<long long>(CGAL::Topological_signatures_3::default_signature_dimension);
  std::string distance = "dijkstra", view = "0,0,-1", size = "600,600", output;
  bool no_log = false, edges = false;
};

int run_render(const Render_options& o);

} // namespace
} // namespace toposig

#ifdef TOPOSIG_WITH_CAIRO

#include "Array_io.h"
#include "Mesh_io.h"
#include "Output_file.h"
#include "Text_input.h"

#include <CGAL/Topological_signatures_3.h>

#include <cairo.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>

namespace toposig {

namespace TS = CGAL::Topological_signatures_3;

namespace {

typedef Kernel::Vector_3 Vec;

Vec normalized(const Vec& a)
{
  const double n = std::sqrt(a.squared_length());
  return n > 0 ? a / n : a;
}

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

Vec parse_view(const std::string& text)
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
  return Vec(c[0] / scale, c[1] / scale, c[2] / scale);
}

/// An orthonormal frame seen from the eye: `right` and `up` span the picture,
/// `toward` points to the eye (larger depth = nearer).
struct Camera
{
  Vec right, up, toward;
};

Camera camera_looking_along(const Vec& direction)
{
  Camera c;
  c.toward = normalized(-direction);
  // y up when possible; looking along y, z takes its place.
  const Vec hint = std::abs(c.toward.y()) > 0.99 ? Vec(0, 0, c.toward.y() > 0 ? -1.0 : 1.0) : Vec(0, 1, 0);
  c.right = normalized(CGAL::cross_product(hint, c.toward));
  c.up = CGAL::cross_product(c.toward, c.right);
  return c;
}

struct Triangle
{
  std::size_t v[3];
  double depth;
  double shade;
  unsigned char real_edges; // bit i: edge v[i] v[i+1] is a mesh edge, not a fan diagonal
};

struct Cairo_deleter
{
  void operator()(cairo_surface_t* s) const { cairo_surface_destroy(s); }
  void operator()(cairo_t* c) const { cairo_destroy(c); }
  void operator()(cairo_pattern_t* p) const { cairo_pattern_destroy(p); }
};

std::string label(double value)
{
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3g", value);
  return buffer;
}

extern "C" cairo_status_t write_to_stream(void* closure, const unsigned char* data, unsigned int length)
{
  std::ostream& out = *static_cast<std::ostream*>(closure);
  out.write(reinterpret_cast<const char*>(data), length);
  return out ? CAIRO_STATUS_SUCCESS : CAIRO_STATUS_WRITE_ERROR;
}

void draw(cairo_t* cr, const Mesh& mesh, const std::vector<double>& value, const Camera& camera, int width,
          int height, bool edges, const std::string& title, const std::string& component)
{
  double low = std::numeric_limits<double>::infinity(), high = -low;
  for (double x : value) {
    low = (std::min)(low, x);
    high = (std::max)(high, x);
  }
  std::vector<Rgb> colour(value.size());
  for (std::size_t i = 0; i < value.size(); ++i)
    colour[i] = viridis(high > low ? (value[i] - low) / (high - low) : 0.5);

  // Projection: picture coordinates (right, up) and depth of each vertex.
  std::vector<Vec> projected(mesh.number_of_vertices());
  double min_x = std::numeric_limits<double>::infinity(), max_x = -min_x, min_y = min_x, max_y = -min_x;
  for (auto v : mesh.vertices()) {
    const auto& p = mesh.point(v);
    const Vec q = p - CGAL::ORIGIN;
    projected[v] = Vec(q * camera.right, q * camera.up, q * camera.toward);
    min_x = (std::min)(min_x, projected[v].x());
    max_x = (std::max)(max_x, projected[v].x());
    min_y = (std::min)(min_y, projected[v].y());
    max_y = (std::max)(max_y, projected[v].y());
  }

  // Layout: the title on top, the colour bar on the right, the mesh centred in
  // the rest with the same scale on both axes.
  const double title_band = 34, bar_band = 96, margin = 12;
  const double area_w = width - bar_band - 2 * margin, area_h = height - title_band - 2 * margin;
  const double extent = (std::max)((std::max)(max_x - min_x, max_y - min_y), 1e-300);
  const double scale = (std::min)(area_w / (std::max)(max_x - min_x, extent * 1e-6),
                                  area_h / (std::max)(max_y - min_y, extent * 1e-6));
  const double centre_x = margin + area_w / 2, centre_y = title_band + margin + area_h / 2;
  const double mid_x = (min_x + max_x) / 2, mid_y = (min_y + max_y) / 2;
  auto px = [&](std::size_t v) { return centre_x + (projected[v].x() - mid_x) * scale; };
  auto py = [&](std::size_t v) { return centre_y - (projected[v].y() - mid_y) * scale; };

  // Lambertian shading, two-sided (the orientation of the faces is not trusted),
  // from a light above left of the eye; the ambient term keeps dark sides readable.
  const Vec light = normalized(camera.toward + 0.5 * camera.up - 0.35 * camera.right);
  std::vector<Triangle> triangles;
  triangles.reserve(2 * mesh.number_of_faces());
  for (auto f : mesh.faces()) {
    std::vector<std::size_t> corner;
    for (auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) corner.push_back(v);
    if (corner.size() < 3) continue;
    // Newell's normal: the face's own, also for a polygon that is not planar.
    Vec normal = CGAL::NULL_VECTOR;
    for (std::size_t i = 0; i < corner.size(); ++i) {
      const auto& a = mesh.point(Mesh::Vertex_index(static_cast<Mesh::size_type>(corner[i])));
      const auto& b = mesh.point(Mesh::Vertex_index(static_cast<Mesh::size_type>(corner[(i + 1) % corner.size()])));
      normal = normal + Vec((a.y() - b.y()) * (a.z() + b.z()), (a.z() - b.z()) * (a.x() + b.x()),
                            (a.x() - b.x()) * (a.y() + b.y()));
    }
    const double shade = 0.35 + 0.65 * std::abs(normalized(normal) * light);
    const std::size_t n = corner.size();
    for (std::size_t i = 1; i + 1 < n; ++i) {
      Triangle t;
      t.v[0] = corner[0];
      t.v[1] = corner[i];
      t.v[2] = corner[i + 1];
      t.depth = (projected[t.v[0]].z() + projected[t.v[1]].z() + projected[t.v[2]].z()) / 3;
      t.shade = shade;
      t.real_edges = static_cast<unsigned char>((i == 1 ? 1 : 0) | 2 | (i + 2 == n ? 4 : 0));
      triangles.push_back(t);
    }
  }
  // Painter's algorithm: the farthest first.
  std::stable_sort(triangles.begin(), triangles.end(),
                   [](const Triangle& a, const Triangle& b) { return a.depth < b.depth; });

  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  for (const Triangle& t : triangles) {
    cairo_move_to(cr, px(t.v[0]), py(t.v[0]));
    cairo_line_to(cr, px(t.v[1]), py(t.v[1]));
    cairo_line_to(cr, px(t.v[2]), py(t.v[2]));
    cairo_close_path(cr);
    // Vertex colours interpolated over the triangle (a one-patch mesh pattern).
    std::unique_ptr<cairo_pattern_t, Cairo_deleter> pattern(cairo_pattern_create_mesh());
    cairo_mesh_pattern_begin_patch(pattern.get());
    cairo_mesh_pattern_move_to(pattern.get(), px(t.v[0]), py(t.v[0]));
    cairo_mesh_pattern_line_to(pattern.get(), px(t.v[1]), py(t.v[1]));
    cairo_mesh_pattern_line_to(pattern.get(), px(t.v[2]), py(t.v[2]));
    double mean[3] = {0, 0, 0};
    for (unsigned int k = 0; k < 3; ++k) {
      const Rgb& c = colour[t.v[k]];
      cairo_mesh_pattern_set_corner_color_rgb(pattern.get(), k, c.r / 255.0 * t.shade, c.g / 255.0 * t.shade,
                                              c.b / 255.0 * t.shade);
      mean[0] += c.r / 765.0 * t.shade;
      mean[1] += c.g / 765.0 * t.shade;
      mean[2] += c.b / 765.0 * t.shade;
    }
    cairo_mesh_pattern_end_patch(pattern.get());
    cairo_set_source(cr, pattern.get());
    cairo_fill_preserve(cr);
    // A hairline of the mean colour covers the antialiasing seams between
    // neighbouring triangles, through which the background would show.
    cairo_set_source_rgb(cr, mean[0], mean[1], mean[2]);
    cairo_set_line_width(cr, 0.6);
    cairo_stroke(cr);
    if (edges) {
      for (int i = 0; i < 3; ++i)
        if (t.real_edges & (1 << i)) {
          cairo_move_to(cr, px(t.v[i]), py(t.v[i]));
          cairo_line_to(cr, px(t.v[(i + 1) % 3]), py(t.v[(i + 1) % 3]));
        }
      cairo_set_source_rgba(cr, 0, 0, 0, 0.3);
      cairo_set_line_width(cr, 0.5);
      cairo_stroke(cr);
    }
  }

  // Title, in a smaller font when the picture is too narrow for it.
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_text_extents_t extents;
  for (double font_size = 15; font_size >= 6; font_size -= 1) {
    cairo_set_font_size(cr, font_size);
    cairo_text_extents(cr, title.c_str(), &extents);
    if (extents.width <= width - 2 * margin) break;
  }
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_move_to(cr, (width - extents.width) / 2 - extents.x_bearing, 24);
  cairo_show_text(cr, title.c_str());

  // Colour bar: the maximum on top.
  const double bar_x = width - bar_band + 16, bar_w = 14, bar_top = height * 0.3, bar_h = height * 0.4;
  std::unique_ptr<cairo_pattern_t, Cairo_deleter> ramp(cairo_pattern_create_linear(0, bar_top + bar_h, 0, bar_top));
  for (int k = 0; k <= 16; ++k) {
    const Rgb c = viridis(k / 16.0);
    cairo_pattern_add_color_stop_rgb(ramp.get(), k / 16.0, c.r / 255.0, c.g / 255.0, c.b / 255.0);
  }
  cairo_rectangle(cr, bar_x, bar_top, bar_w, bar_h);
  cairo_set_source(cr, ramp.get());
  cairo_fill_preserve(cr);
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_line_width(cr, 0.8);
  cairo_stroke(cr);
  cairo_set_font_size(cr, 14);
  cairo_move_to(cr, bar_x, bar_top - 12);
  cairo_show_text(cr, component.c_str());
  cairo_set_font_size(cr, 11);
  cairo_move_to(cr, bar_x + bar_w + 5, bar_top + 4);
  cairo_show_text(cr, label(high).c_str());
  cairo_move_to(cr, bar_x + bar_w + 5, bar_top + bar_h + 4);
  cairo_show_text(cr, label(low).c_str());
}

int run_render(const Render_options& o)
{
  // The command line is checked before the (long) computation.
  const std::string output_path = picture_output_path(o.output, ".png");
  const std::string& distance = o.distance;
  const long long dim = o.dim, color_by = o.color_by;
  if (color_by >= dim)
    throw Usage_error("--color-by " + std::to_string(color_by) + " is out of range: the signatures have " +
                      std::to_string(dim) + " components, 0 to " + std::to_string(dim - 1));
  const bool use_log = !o.no_log;
  const Camera camera = camera_looking_along(parse_view(o.view));
  int size[2] = {600, 600};
  const std::vector<std::string> parts = split(o.size, 2, "--size");
  for (int i = 0; i < 2; ++i) {
    const long long s = parse_integer(parts[i], "--size");
    // Below 200 pixels the colour bar and the title leave no room for the mesh.
    if (s < 200 || s > 8192) throw Usage_error("--size must be between 200 and 8192 pixels, not " + parts[i]);
    size[i] = static_cast<int>(s);
  }

  const std::string path = o.mesh.path();
  const Mesh mesh = read_mesh(path);
  require_vertices_and_edges(mesh, path);
  if (mesh.number_of_faces() == 0) throw Usage_error(path + " has no faces to draw");
  Output_file output(output_path); // before the computation: an unwritable output fails at once

  std::vector<std::vector<double> > signatures(mesh.number_of_vertices());
  auto signature_map = boost::make_iterator_property_map(signatures.begin(), get(boost::vertex_index, mesh));
  auto np = TS::parameters::signature_dimension(static_cast<std::size_t>(dim)).use_log_scaling(use_log);
  if (distance == "exact")
    TS::compute_vertex_signatures<CGAL::Parallel_if_available_tag>(
        mesh, signature_map, np.distance_backend(TS::Exact_geodesic_distance()));
  else if (distance == "heat")
    TS::compute_vertex_signatures<CGAL::Parallel_if_available_tag>(
        mesh, signature_map, np.distance_backend(TS::Heat_method_distance<>()));
  else
    TS::compute_vertex_signatures<CGAL::Parallel_if_available_tag>(
        mesh, signature_map, np.distance_backend(TS::Dijkstra_distance()));
  std::vector<double> value(mesh.number_of_vertices());
  for (auto v : mesh.vertices()) value[v] = signatures[v][static_cast<std::size_t>(color_by)];

  std::unique_ptr<cairo_surface_t, Cairo_deleter> surface(
      cairo_image_surface_create(CAIRO_FORMAT_RGB24, size[0], size[1]));
  if (cairo_surface_status(surface.get()) != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error(std::string("cannot create the picture: ") +
                             cairo_status_to_string(cairo_surface_status(surface.get())));
  {
    std::unique_ptr<cairo_t, Cairo_deleter> cr(cairo_create(surface.get()));
    const std::string name = path.substr(path.find_last_of('/') + 1);
    const std::string component = "s" + std::to_string(color_by);
    draw(cr.get(), mesh, value, camera, size[0], size[1], o.edges,
         name + ", signature component " + component + " (" + distance + (use_log ? ", log(1 + t))" : ", raw)"),
         component);
  }
  const cairo_status_t status = cairo_surface_write_to_png_stream(surface.get(), write_to_stream, &output.stream());
  if (status != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error(std::string("cannot write the PNG: ") + cairo_status_to_string(status));
  output.commit();
  return 0;
}

} // namespace
} // namespace toposig

#else // TOPOSIG_WITH_CAIRO

namespace toposig {
namespace {

int run_render(const Render_options&)
{
  // An error, not a usage error: the command line may be right, the build lacks it.
  throw std::runtime_error("this toposig was built without cairo: install libcairo2-dev and rebuild to render");
}

} // namespace
} // namespace toposig

#endif // TOPOSIG_WITH_CAIRO

namespace toposig {

Command add_render_command(CLI::App& toposig)
{
  CLI::App* app =
      add_command(toposig, "render", "the mesh coloured by a signature component, as a PNG picture",
                  "Computes the signature of every vertex and draws the mesh coloured by component K (viridis over "
                  "its minimum..maximum, with a colour bar), shaded by the face normals, in an orthographic view of "
                  "the whole mesh.");
  auto o = std::make_shared<Render_options>();
  o->mesh.add_to(app);
  add_integer(app, "--color-by", o->color_by, 0, std::numeric_limits<long long>::max(),
              "the component that colours the mesh")
      ->type_name("K");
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
