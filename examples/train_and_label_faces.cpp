// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

// Trains a face labeler on a mesh and its per-face labels, saves and reloads
// the model, labels a moved and scaled copy of the mesh (which the labeler has
// not seen: its features are invariant under similarities) and scores the
// labeling against the labels it was trained on.
//
// Usage: train_and_label_faces [MESH [LABELS [FOUND]]]  (LABELS: one label per
// face and line, or `bands`: for a demonstration, three bands of the mesh along
// the longest side of its bounding box, cut at 40 % and 70 %, the default;
// FOUND: where to write the labels found on the copy, in the same form).

#include "example_mesh.h"

#include <CGAL/Topological_signatures_3/Segmentation/face_features.h>
#include <CGAL/Topological_signatures_3/Segmentation/face_labeling.h>

#include <CGAL/Polygon_mesh_processing/bbox.h>

#include <cmath>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace TS = CGAL::Topological_signatures_3;
typedef boost::graph_traits<Mesh>::face_descriptor face_descriptor;

int main(int argc, char** argv)
{
  Mesh mesh;
  if (!read_example_mesh(argc, argv, mesh)) return 1;
  auto labels = mesh.add_property_map<face_descriptor, int>("f:label").first;
  if (argc > 2 && std::string(argv[2]) != "bands") {
    std::ifstream label_file(argv[2]);
    for (face_descriptor f : mesh.faces())
      if (!(label_file >> labels[f])) {
        std::cerr << "cannot read one label per face from " << argv[2] << "\n";
        return 1;
      }
  } else {
    const CGAL::Bbox_3 box = CGAL::Polygon_mesh_processing::bbox(mesh);
    int axis = 0;
    for (int i = 1; i < 3; ++i)
      if (box.max(i) - box.min(i) > box.max(axis) - box.min(axis)) axis = i;
    for (face_descriptor f : mesh.faces()) {
      double t = 0;
      for (auto v : vertices_around_face(mesh.halfedge(f), mesh))
        t += (mesh.point(v)[axis] - box.min(axis)) / (box.max(axis) - box.min(axis)) / 3;
      labels[f] = t < 0.4 ? 0 : t < 0.7 ? 1 : 2;
    }
  }

  // The features of every face (classical, heat kernel signature, topological
  // signature), then a random forest trained on them.
  const TS::Face_feature_options options;
  auto features = mesh.add_property_map<face_descriptor, std::vector<double> >("f:features").first;
  TS::compute_face_features<CGAL::Parallel_if_available_tag>(mesh, features, options);
  TS::Face_labeling_training_set training(options);
  training.add_shape(mesh, features, labels);
  // One training shape: the CRF weight is given (with several, it is chosen
  // by leaving one out).
  const auto parameters = TS::parameters::number_of_trees(30).smoothness(0.1);
  TS::Face_labeling_model model = TS::train_face_labeling_model<CGAL::Parallel_if_available_tag>(training, parameters);

  // Saved and read back, as a program that labels later would.
  std::stringstream file(std::ios::in | std::ios::out | std::ios::binary);
  TS::write_face_labeling_model(file, model);
  model = TS::read_face_labeling_model(file);

  // A copy turned by 1 radian about z, scaled by 2.5 and moved.
  Mesh copy = mesh;
  for (auto v : copy.vertices()) {
    const K::Point_3 p = mesh.point(v);
    copy.point(v) = K::Point_3(2.5 * (std::cos(1.) * p.x() - std::sin(1.) * p.y()) + 4,
                               2.5 * (std::sin(1.) * p.x() + std::cos(1.) * p.y()), 2.5 * p.z() - 1);
  }
  auto copy_features = copy.add_property_map<face_descriptor, std::vector<double> >("f:features").first;
  TS::compute_face_features<CGAL::Parallel_if_available_tag>(copy, copy_features, model.features);
  auto found = copy.add_property_map<face_descriptor, int>("f:found").first;
  TS::label_faces<CGAL::Parallel_if_available_tag>(model, copy, copy_features, found);

  std::vector<int> truth, predicted;
  for (face_descriptor f : mesh.faces()) {
    truth.push_back(labels[f]);
    predicted.push_back(found[f]);
  }
  const TS::Face_adjacency adjacency = TS::face_adjacency(copy);
  const std::vector<std::size_t> segments = TS::label_connected_components(predicted, adjacency.edges);
  const std::vector<std::size_t> true_segments = TS::label_connected_components(truth, adjacency.edges);
  std::cout << model.label_count << " labels, CRF weight " << model.smoothness << "\n"
            << "accuracy " << TS::labeling_accuracy(predicted, truth, adjacency.face_areas) << "\n"
            << "rand_index_error " << TS::rand_index_error(segments, true_segments) << "\n";
  if (argc > 3) {
    std::ofstream out(argv[3]);
    for (int label : predicted) out << label << '\n';
    if (!out.flush()) {
      std::cerr << "cannot write " << argv[3] << "\n";
      return 1;
    }
  }
  return 0;
}
