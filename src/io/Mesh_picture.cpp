// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#include "Mesh_picture.h"

#include <CGAL/Bbox_3.h>

#include <algorithm>
#include <cmath>
#include <limits>

#ifdef TOPOSIG_WITH_CAIRO

#include "Array_io.h"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <stdexcept>

namespace toposig {

namespace {

typedef Kernel::Vector_3 Vec;

Vec normalized(const Vec& a)
{
  const double n = std::sqrt(a.squared_length());
  return n > 0 ? a / n : a;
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
  std::size_t face;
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

void draw(cairo_t* cr, const Mesh& mesh, const Mesh_colouring& colouring, const Camera& camera, int width,
          int height, bool edges, const std::string& title)
{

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
  const double title_band = 34, bar_band = colouring.legend.empty() ? 0 : 96, margin = 12;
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
      t.face = f;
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
      const Rgb& c = colouring.face.empty() ? colouring.vertex[t.v[k]] : colouring.face[t.face];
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

  if (colouring.legend.empty()) return;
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
  cairo_show_text(cr, colouring.legend.c_str());
  cairo_set_font_size(cr, 11);
  cairo_move_to(cr, bar_x + bar_w + 5, bar_top + 4);
  cairo_show_text(cr, label(colouring.high).c_str());
  cairo_move_to(cr, bar_x + bar_w + 5, bar_top + bar_h + 4);
  cairo_show_text(cr, label(colouring.low).c_str());
}

} // namespace

bool can_write_png() { return true; }

void write_mesh_png(std::ostream& out, const Mesh& mesh, const Mesh_colouring& colouring, const Kernel::Vector_3& view,
                    int width, int height, bool edges, const std::string& title)
{
  const Camera camera = camera_looking_along(view);
  std::unique_ptr<cairo_surface_t, Cairo_deleter> surface(cairo_image_surface_create(CAIRO_FORMAT_RGB24, width, height));
  if (cairo_surface_status(surface.get()) != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error(std::string("cannot create the picture: ") +
                             cairo_status_to_string(cairo_surface_status(surface.get())));
  {
    std::unique_ptr<cairo_t, Cairo_deleter> cr(cairo_create(surface.get()));
    draw(cr.get(), mesh, colouring, camera, width, height, edges, title);
  }
  const cairo_status_t status = cairo_surface_write_to_png_stream(surface.get(), write_to_stream, &out);
  if (status != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error(std::string("cannot write the PNG: ") + cairo_status_to_string(status));
}

} // namespace toposig

#else // TOPOSIG_WITH_CAIRO

#include <stdexcept>

namespace toposig {

bool can_write_png() { return false; }

void write_mesh_png(std::ostream&, const Mesh&, const Mesh_colouring&, const Kernel::Vector_3&, int, int, bool,
                    const std::string&)
{
  throw std::runtime_error("built without cairo: no PNG picture");
}

} // namespace toposig

#endif // TOPOSIG_WITH_CAIRO

namespace toposig {

Mesh_colouring viridis_colouring(const std::vector<double>& value, const std::string& legend)
{
  Mesh_colouring c;
  c.legend = legend;
  c.low = std::numeric_limits<double>::infinity();
  c.high = -c.low;
  for (double x : value) {
    c.low = (std::min)(c.low, x);
    c.high = (std::max)(c.high, x);
  }
  for (double x : value) c.vertex.push_back(viridis(c.high > c.low ? (x - c.low) / (c.high - c.low) : 0.5));
  return c;
}

Mesh_colouring label_colouring(const std::vector<std::size_t>& face_labels)
{
  // Matplotlib's tab20, the strong colours first: neighbouring labels stay apart.
  static const unsigned char palette[20][3] = {
      {31, 119, 180}, {255, 127, 14}, {44, 160, 44},   {214, 39, 40},   {148, 103, 189},
      {140, 86, 75},  {227, 119, 194}, {127, 127, 127}, {188, 189, 34},  {23, 190, 207},
      {174, 199, 232}, {255, 187, 120}, {152, 223, 138}, {255, 152, 150}, {197, 176, 213},
      {196, 156, 148}, {247, 182, 210}, {199, 199, 199}, {219, 219, 141}, {158, 218, 229}};
  Mesh_colouring c;
  for (std::size_t label : face_labels) {
    const unsigned char* rgb = palette[label % 20];
    c.face.push_back(Rgb{rgb[0], rgb[1], rgb[2]});
  }
  return c;
}

Mesh_colouring position_colouring(const Mesh& mesh)
{
  const CGAL::Bbox_3 box = CGAL::bbox_3(mesh.points().begin(), mesh.points().end());
  auto channel = [&](double x, int axis) {
    const double extent = box.max(axis) - box.min(axis);
    const double t = extent > 0 ? (x - box.min(axis)) / extent : 0.5;
    return static_cast<unsigned char>(std::lround(40 + 215 * (std::min)(1.0, (std::max)(0.0, t))));
  };
  Mesh_colouring c;
  for (auto v : mesh.vertices()) {
    const auto& p = mesh.point(v);
    c.vertex.push_back(Rgb{channel(p.x(), 0), channel(p.y(), 1), channel(p.z(), 2)});
  }
  return c;
}

} // namespace toposig
