// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

// Shape matching with the library: the probe weights of the functional map are
// learned on a training pair whose correspondence is known, then a second pair
// is matched with them and without them.  The pairs are a mesh and two copies of
// it, each rigidly moved, re-indexed and jittered (so the true maps are known
// and the copies are near, not exact, isometries).
//
// usage: match_with_learned_weights [MESH]   (default: examples/data/hand.off)

#include <CGAL/Topological_signatures_3/Shape_matching/map_evaluation.h>
#include <CGAL/Topological_signatures_3/Shape_matching/match_shapes.h>
#include <CGAL/Topological_signatures_3/Shape_matching/probe_weight_learning.h>

#include "example_mesh.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <numeric>
#include <random>
#include <vector>

namespace TS = CGAL::Topological_signatures_3;

// A rotated, translated copy of `mesh` with its vertices shuffled and moved by
// up to `jitter` times the mean edge length; `image[i]` is the copy of vertex i.
Mesh moved_copy(const Mesh& mesh, unsigned seed, double angle, double jitter, std::vector<std::size_t>& image)
{
  const std::size_t n = mesh.number_of_vertices();
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t(0));
  std::mt19937 random(seed);
  std::shuffle(order.begin(), order.end(), random);
  image.assign(n, 0);
  for (std::size_t k = 0; k < n; ++k) image[order[k]] = k;
  double mean_edge = 0;
  for (auto e : mesh.edges()) mean_edge += std::sqrt(CGAL::to_double(CGAL::squared_distance(
                                   mesh.point(mesh.vertex(e, 0)), mesh.point(mesh.vertex(e, 1)))));
  mean_edge /= double(mesh.number_of_edges());
  std::uniform_real_distribution<double> noise(-jitter * mean_edge, jitter * mean_edge);
  Mesh copy;
  std::vector<Mesh::Vertex_index> vertices(n);
  for (std::size_t k = 0; k < n; ++k) {
    const K::Point_3& p = mesh.point(Mesh::Vertex_index(static_cast<Mesh::size_type>(order[k])));
    const double x = std::cos(angle) * p.x() - std::sin(angle) * p.y(),
                 y = std::sin(angle) * p.x() + std::cos(angle) * p.y();
    vertices[k] = copy.add_vertex(K::Point_3(x + 2 + noise(random), y - 1 + noise(random), p.z() + noise(random)));
  }
  for (auto f : mesh.faces()) {
    std::vector<Mesh::Vertex_index> corners;
    for (auto v : mesh.vertices_around_face(mesh.halfedge(f))) corners.push_back(vertices[image[v.idx()]]);
    copy.add_face(corners);
  }
  return copy;
}

int main(int argc, char** argv)
{
  Mesh mesh;
  if (!read_example_mesh(argc, argv, mesh)) return 1;
  if (!CGAL::is_triangle_mesh(mesh)) {
    std::cerr << "the functional maps need a triangle mesh\n";
    return 1;
  }
  std::vector<std::size_t> train_truth, test_truth;
  const Mesh train_copy = moved_copy(mesh, 1, 0.4, 0.3, train_truth);
  const Mesh test_copy = moved_copy(mesh, 2, -1.2, 0.3, test_truth);

  // Each shape is prepared once: unit-area scaling, basis, HKS, WKS, signatures.
  // The same named parameters serve every call: the estimated maps themselves
  // are compared, without ZoomOut, and each is the one map of its weights (no
  // choice among candidates, which would try unit weights too).
  const auto np = TS::parameters::basis_size(60).use_zoomout(false).compare_candidates(false);
  const TS::Matching_shape source = TS::prepare_matching_shape(mesh, np);
  const TS::Matching_shape train = TS::prepare_matching_shape(train_copy, np);
  const TS::Matching_shape test = TS::prepare_matching_shape(test_copy, np);

  // The training pair: the correspondence known at every 4th vertex.
  TS::Matching_training_pair pair;
  pair.source = &source;
  pair.target = &train;
  for (std::size_t i = 0; i < train_truth.size(); i += 4) {
    pair.source_points.push_back(i);
    pair.target_points.push_back(train_truth[i]);
  }
  const TS::Probe_weight_learning_result learned = TS::learn_probe_weights({pair}, np);
  std::cout << learned.weights.size() << " probe weights learned in " << learned.iterations
            << " iterations (objective " << learned.initial_loss << " -> " << learned.final_loss << ")\n";

  // The test pair, with unit and with learned weights: mean geodesic error / sqrt(area).
  std::vector<std::size_t> all(mesh.number_of_vertices());
  std::iota(all.begin(), all.end(), std::size_t(0));
  std::vector<TS::Point_to_point_map> maps;
  maps.push_back(TS::match_prepared_shapes(source, test, np).final_map());
  maps.push_back(TS::match_prepared_shapes(source, test, np.probe_weights(learned.weights)).final_map());
  const std::vector<TS::Map_errors> errors = TS::evaluate_maps(test_copy, maps, all, test_truth, {});
  const char* names[] = {"unit weights", "learned weights"};
  for (std::size_t m = 0; m < maps.size(); ++m) {
    const double mean = std::accumulate(errors[m].strict.begin(), errors[m].strict.end(), 0.) / double(all.size());
    std::cout << names[m] << ": mean error " << mean << '\n';
  }
  return 0;
}
