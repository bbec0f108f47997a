// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

// Shape matching with the library: a mesh is matched to a rotated, translated
// copy of itself whose vertices are in reverse order, so that the true map is
// known; match_shapes() writes the image of each vertex into a vertex property
// map, and evaluate_maps() measures the geodesic errors against the truth.
//
// usage: match_two_meshes [MESH]   (default: examples/data/hand.off)

#include <CGAL/Topological_signatures_3/Shape_matching/map_evaluation.h>
#include <CGAL/Topological_signatures_3/Shape_matching/match_shapes.h>

#include "example_mesh.h"

#include <CGAL/Aff_transformation_3.h>

#include <cmath>
#include <iostream>
#include <numeric>
#include <vector>

namespace TS = CGAL::Topological_signatures_3;
typedef boost::graph_traits<Mesh>::vertex_descriptor vertex_descriptor;

int main(int argc, char** argv)
{
  Mesh source;
  if (!read_example_mesh(argc, argv, source)) return 1;
  if (!CGAL::is_triangle_mesh(source)) {
    std::cerr << "the functional maps need a triangle mesh\n";
    return 1;
  }

  // The target: each vertex rotated by 1 radian about z and translated, the
  // vertices added in reverse order; copy_of[v] is the copy of source vertex v.
  const double c = std::cos(1.), s = std::sin(1.);
  const K::Aff_transformation_3 motion(c, -s, 0, 2, s, c, 0, -1, 0, 0, 1, 0.5);
  Mesh target;
  auto copy_of = source.add_property_map<vertex_descriptor, vertex_descriptor>("v:copy").first;
  const std::vector<vertex_descriptor> order(source.vertices().begin(), source.vertices().end());
  for (auto v = order.rbegin(); v != order.rend(); ++v) copy_of[*v] = target.add_vertex(motion(source.point(*v)));
  for (auto f : source.faces()) {
    std::vector<vertex_descriptor> corners;
    for (vertex_descriptor v : source.vertices_around_face(source.halfedge(f))) corners.push_back(copy_of[v]);
    target.add_face(corners);
  }

  // The match: for each source vertex, its image on the target.  The named
  // parameters are those of the matching (here the default values, written
  // out); CGAL::Parallel_tag as the template argument would use all cores.
  auto images = source.add_property_map<vertex_descriptor, vertex_descriptor>("v:image").first;
  TS::match_shapes(source, target, images,
                   TS::parameters::basis_size(120).functional_map_size(30).use_signature(true));

  // The evaluation works on vertex indices: the map, and the truth at every vertex.
  const auto source_index = get(boost::vertex_index, source), target_index = get(boost::vertex_index, target);
  TS::Point_to_point_map map(source.number_of_vertices());
  std::vector<std::size_t> points, truth;
  for (vertex_descriptor v : source.vertices()) {
    map[get(source_index, v)] = get(target_index, images[v]);
    points.push_back(get(source_index, v));
    truth.push_back(get(target_index, copy_of[v]));
  }
  const TS::Map_errors errors = TS::evaluate_maps(target, {map}, points, truth, {}).front();
  const double mean = std::accumulate(errors.strict.begin(), errors.strict.end(), 0.) / double(points.size());
  std::cout << source.number_of_vertices() << " vertices matched\n"
            << "mean geodesic error: " << mean << " (in units of sqrt(area))\n"
            << "fraction within 0.05: " << TS::cumulative_error_curve(errors.strict, {0.05}).front() << '\n';
  return 0;
}
