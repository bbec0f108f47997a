// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

// Supervised face labeling from the library: the features on two mesh types
// and through a cache, a labeler trained on a mesh carved in slabs and applied
// to a moved copy, the model file read back, and the errors.

#include <boost/test/unit_test.hpp>

#include <CGAL/Topological_signatures_3/Segmentation/face_features.h>
#include <CGAL/Topological_signatures_3/Segmentation/face_labeling.h>

#include "test_meshes.h"

#include <CGAL/Polyhedron_3.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/boost/graph/copy_face_graph.h>
#include <CGAL/boost/graph/generators.h>
#include <CGAL/boost/graph/graph_traits_Polyhedron_3.h>
#include <CGAL/boost/graph/properties_Polyhedron_3.h>

#include <cmath>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace TS = CGAL::Topological_signatures_3;
typedef CGAL::Polyhedron_3<K> Polyhedron;
typedef std::vector<std::vector<double> > Rows;

// A FaceFeatureCache in memory that counts its hits and stores.
struct Memory_cache
{
  std::map<std::string, std::vector<double> > entries;
  std::size_t hits = 0, stores = 0;
  bool find(const std::string& key, std::size_t rows, std::size_t columns, std::vector<double>& values)
  {
    const auto it = entries.find(key);
    if (it == entries.end() || it->second.size() != rows * columns) return false;
    values = it->second;
    ++hits;
    return true;
  }
  void store(const std::string& key, std::size_t, std::size_t, const std::vector<double>& values)
  {
    entries[key] = values;
    ++stores;
  }
};

Rows features_of(const Mesh& mesh, const TS::Face_feature_options& options, Memory_cache* cache = nullptr)
{
  Rows rows(mesh.number_of_faces());
  const auto map = boost::make_iterator_property_map(rows.begin(), get(boost::face_index, mesh));
  Memory_cache none;
  TS::compute_face_features(mesh, map, options, TS::parameters::feature_cache(std::ref(cache ? *cache : none)));
  return rows;
}

// The elephant turned about z by `angle`, scaled by `scale` and moved.
Mesh moved(const Mesh& mesh, double angle, double scale)
{
  Mesh m = mesh;
  const double c = std::cos(angle), s = std::sin(angle);
  for (Vertex v : m.vertices()) {
    const Point p = mesh.point(v);
    m.point(v) = Point(scale * (c * p.x() - s * p.y()) + 1, scale * (s * p.x() + c * p.y()) - 2, scale * p.z() + 0.5);
  }
  return m;
}

// Three slabs along x (the elephant's longest axis), cut at 40 % and 70 %.
std::vector<int> slab_labels(const Mesh& mesh)
{
  double low = mesh.point(*mesh.vertices().begin()).x(), high = low;
  for (Vertex v : mesh.vertices()) {
    low = (std::min)(low, mesh.point(v).x());
    high = (std::max)(high, mesh.point(v).x());
  }
  std::vector<int> labels;
  for (auto f : mesh.faces()) {
    double x = 0;
    for (Vertex v : vertices_around_face(mesh.halfedge(f), mesh)) x += mesh.point(v).x() / 3;
    const double t = (x - low) / (high - low);
    labels.push_back(t < 0.4 ? 0 : t < 0.7 ? 1 : 2);
  }
  return labels;
}

} // namespace

BOOST_AUTO_TEST_CASE(face_features_are_the_same_on_polyhedron_and_surface_mesh)
{
  const Mesh mesh = read(data("elephant.off"));
  TS::Face_feature_options options;
  options.signature_radii = {std::numeric_limits<double>::infinity(), 0.5};
  const Rows expected = features_of(mesh, options);
  const std::vector<std::string> names = TS::face_feature_names(options);
  BOOST_REQUIRE_EQUAL(expected.front().size(), names.size());

  // Read from the file: the vertices and faces in the same order (the
  // classical features sample vertices by index, and the tie rule of the
  // diagrams orders equal values by index).
  Polyhedron polyhedron;
  BOOST_REQUIRE(CGAL::IO::read_polygon_mesh(data("elephant.off"), polyhedron));
  auto rows = get(CGAL::dynamic_face_property_t<std::vector<double> >(), polyhedron);
  // The same options as named parameters, two threads.
  const std::vector<std::string> polyhedron_names = TS::compute_face_features<CGAL::Parallel_if_available_tag>(
      polyhedron, rows,
      TS::parameters::signature_radii(options.signature_radii).number_of_threads(2));
  BOOST_CHECK(polyhedron_names == names);
  std::size_t i = 0;
  std::vector<double> largest(names.size(), 0.);
  for (auto f : faces(polyhedron)) {
    const std::vector<double>& row = get(rows, f);
    BOOST_REQUIRE_EQUAL(row.size(), names.size());
    for (std::size_t c = 0; c < row.size(); ++c)
      largest[c] = (std::max)(largest[c], std::abs(row[c] - expected[i][c]) / (1 + std::abs(expected[i][c])));
    ++i;
  }
  for (std::size_t c = 0; c < names.size(); ++c) if (largest[c] > 1e-9) BOOST_TEST_MESSAGE(names[c] << " " << largest[c]);
  BOOST_TEST_MESSAGE("largest relative difference, Polyhedron_3 against Surface_mesh: "
                     << *std::max_element(largest.begin(), largest.end()));
  BOOST_CHECK_LE(*std::max_element(largest.begin(), largest.end()), 1e-9);
}

BOOST_AUTO_TEST_CASE(the_feature_cache_serves_a_second_run)
{
  const Mesh mesh = read(data("elephant.off"));
  TS::Face_feature_options options;
  options.signature_radii = {0.5, std::numeric_limits<double>::infinity()};
  Memory_cache cache;
  const Rows first = features_of(mesh, options, &cache);
  // Classical, heat kernel, global and local vertex signatures.
  BOOST_CHECK_EQUAL(cache.stores, 4u);
  BOOST_CHECK_EQUAL(cache.hits, 0u);
  const Rows second = features_of(mesh, options, &cache);
  BOOST_CHECK_EQUAL(cache.stores, 4u);
  BOOST_CHECK_EQUAL(cache.hits, 4u);
  BOOST_CHECK(first == second);
  // Without a cache: the same rows.
  BOOST_CHECK(features_of(mesh, options) == first);
  // A cache entry of another shape is not served: it is recomputed.
  for (auto& entry : cache.entries) entry.second.pop_back();
  BOOST_CHECK(features_of(mesh, options, &cache) == first);
  BOOST_CHECK_EQUAL(cache.stores, 8u);
}

BOOST_AUTO_TEST_CASE(a_labeler_trained_on_slabs_finds_them_on_a_moved_copy)
{
  const Mesh mesh = read(data("elephant.off"));
  const std::vector<int> truth = slab_labels(mesh);
  const Mesh first = moved(mesh, 0.5236, 3.0), test = moved(mesh, 1.309, 0.25);
  const auto face_index = get(boost::face_index, mesh);
  const TS::Face_feature_options options;
  TS::Face_labeling_training_set set(options);
  for (const Mesh* m : {&mesh, &first}) {
    Rows rows = features_of(*m, options);
    set.add_shape(*m, boost::make_iterator_property_map(rows.begin(), face_index),
                  boost::make_iterator_property_map(truth.begin(), face_index));
  }
  std::size_t folds = 0;
  const TS::Face_labeling_model model = TS::train_face_labeling_model(
      set, TS::parameters::number_of_trees(20).samples_per_shape(2000).progress_callback([&](std::size_t done,
                                                                                           std::size_t total) {
        BOOST_CHECK_EQUAL(done, ++folds);
        BOOST_CHECK_EQUAL(total, 2u);
        return true;
      }));
  BOOST_CHECK_EQUAL(folds, 2u);
  BOOST_CHECK_EQUAL(model.label_count, 3u);
  // On two threads: the same model.
  const TS::Face_labeling_model parallel = TS::train_face_labeling_model<CGAL::Parallel_if_available_tag>(
      set, TS::parameters::number_of_trees(20).samples_per_shape(2000).number_of_threads(2));
  BOOST_CHECK(parallel.payload == model.payload);
  BOOST_CHECK_EQUAL(parallel.smoothness, model.smoothness);
  BOOST_CHECK_EQUAL(model.smoothness_errors.size(), 6u);

  // Labeled as a Polyhedron_3.
  Polyhedron polyhedron;
  CGAL::copy_face_graph(test, polyhedron);
  auto rows = get(CGAL::dynamic_face_property_t<std::vector<double> >(), polyhedron);
  TS::compute_face_features(polyhedron, rows, model.features);
  auto labels = get(CGAL::dynamic_face_property_t<int>(), polyhedron);
  std::vector<double> probabilities;
  TS::label_faces(model, polyhedron, rows, labels, TS::parameters::label_probabilities(&probabilities));
  std::vector<int> found;
  for (auto f : faces(polyhedron)) found.push_back(get(labels, f));
  const TS::Face_adjacency adjacency = TS::face_adjacency(test);
  const double accuracy = TS::labeling_accuracy(found, truth, adjacency.face_areas);
  BOOST_TEST_MESSAGE("accuracy on the moved copy " << accuracy);
  BOOST_CHECK_GE(accuracy, 0.85);
  // With a CRF weight of 0: the most probable label of each face.
  BOOST_REQUIRE_EQUAL(probabilities.size(), 3 * found.size());
  TS::label_faces(model, polyhedron, rows, labels, TS::parameters::smoothness(0.));
  std::size_t i = 0;
  for (auto f : faces(polyhedron)) {
    const double* p = &probabilities[3 * i++];
    BOOST_CHECK_EQUAL(get(labels, f), std::max_element(p, p + 3) - p);
  }

  // The model file read back labels alike.
  std::stringstream file(std::ios::in | std::ios::out | std::ios::binary);
  TS::write_face_labeling_model(file, model);
  const std::string bytes = file.str();
  const TS::Face_labeling_model read = TS::read_face_labeling_model(file);
  BOOST_CHECK(read.payload == model.payload);
  BOOST_CHECK_EQUAL(read.smoothness, model.smoothness);
  BOOST_CHECK(read.feature_names == model.feature_names);
  auto again = get(CGAL::dynamic_face_property_t<int>(), polyhedron);
  TS::label_faces(read, polyhedron, rows, again);
  TS::label_faces(model, polyhedron, rows, labels);
  for (auto f : faces(polyhedron)) BOOST_CHECK_EQUAL(get(again, f), get(labels, f));
  // Truncated, or a payload byte changed: refused.
  const auto refused = [](const std::string& text, const std::string& why) {
    std::istringstream in(text, std::ios::in | std::ios::binary);
    try {
      TS::read_face_labeling_model(in);
      BOOST_ERROR("accepted a model that is " << why);
    } catch (const TS::Invalid_face_labeling_model& e) {
      BOOST_TEST_MESSAGE(why << ": " << e.what());
    }
  };
  refused(bytes.substr(0, bytes.size() - 1), "truncated");
  std::string changed = bytes;
  changed[bytes.size() - 10] ^= 1;
  refused(changed, "changed");
  refused("toposig-labeling-model 7\n", "of a later version");
}

BOOST_AUTO_TEST_CASE(the_knn_baseline_votes_with_its_nearest_training_faces)
{
  const Mesh mesh = read(data("elephant.off"));
  const std::vector<int> truth = slab_labels(mesh);
  const auto face_index = get(boost::face_index, mesh);
  TS::Face_feature_options options;
  options.with_classical = options.with_hks = false;
  Rows rows = features_of(mesh, options);
  TS::Face_labeling_training_set set(options);
  const auto row_map = boost::make_iterator_property_map(rows.begin(), face_index);
  set.add_shape(mesh, row_map, boost::make_iterator_property_map(truth.begin(), face_index));
  const TS::Face_labeling_model model = TS::train_face_labeling_model(
      set, TS::parameters::face_classifier(TS::Face_classifier::nearest_neighbours).samples_per_shape(500));
  BOOST_REQUIRE_EQUAL(model.knn_labels.size(), 500u);
  std::vector<int> labels(mesh.number_of_faces());
  TS::label_faces(model, mesh, row_map, boost::make_iterator_property_map(labels.begin(), face_index));
  // The oracle: for each face, the 100 nearest training faces by brute force
  // (Chebyshev), the majority label (ties: the nearest tied label's).
  const std::size_t columns = model.feature_names.size();
  for (std::size_t f = 0; f < labels.size(); f += 97) {
    std::vector<std::pair<double, std::size_t> > near;
    for (std::size_t t = 0; t < model.knn_labels.size(); ++t) {
      double d = 0;
      for (std::size_t c = 0; c < columns; ++c) d = (std::max)(d, std::abs(rows[f][c] - model.knn_rows[t * columns + c]));
      near.emplace_back(d, t);
    }
    std::sort(near.begin(), near.end());
    std::vector<int> votes(3, 0);
    for (std::size_t k = 0; k < 100; ++k) ++votes[model.knn_labels[near[k].second]];
    const int most = *std::max_element(votes.begin(), votes.end());
    int expected = -1;
    for (std::size_t k = 0; k < 100 && expected < 0; ++k)
      if (votes[model.knn_labels[near[k].second]] == most) expected = static_cast<int>(model.knn_labels[near[k].second]);
    BOOST_CHECK_EQUAL(labels[f], expected);
  }
}

BOOST_AUTO_TEST_CASE(bad_training_input_is_refused)
{
  const Mesh mesh = read(data("elephant.off"));
  const auto face_index = get(boost::face_index, mesh);
  TS::Face_feature_options options;
  options.with_classical = options.with_hks = false;
  Rows rows = features_of(mesh, options);
  const auto row_map = boost::make_iterator_property_map(rows.begin(), face_index);
  std::vector<int> labels(mesh.number_of_faces(), 0);
  labels[5] = -1;
  TS::Face_labeling_training_set set(options);
  BOOST_CHECK_THROW(set.add_shape(mesh, row_map, boost::make_iterator_property_map(labels.begin(), face_index)),
                    std::invalid_argument);
  labels[5] = 1;
  BOOST_CHECK_THROW(set.add_shape(mesh, row_map, boost::make_iterator_property_map(labels.begin(), face_index),
                                  TS::parameters::reference_segmentations(
                                      std::vector<std::vector<std::size_t> >{std::vector<std::size_t>(3, 0)})),
                    std::invalid_argument);
  BOOST_CHECK_THROW(TS::train_face_labeling_model(set), std::invalid_argument); // no shape yet
  set.add_shape(mesh, row_map, boost::make_iterator_property_map(labels.begin(), face_index));
  BOOST_CHECK_THROW(TS::train_face_labeling_model(set, TS::parameters::number_of_trees(0)), std::invalid_argument);
  BOOST_CHECK_THROW(TS::train_face_labeling_model(set, TS::parameters::smoothness_grid(std::vector<double>{0, -1})),
                    std::invalid_argument);
  // Rows of another length than the set's features.
  TS::Face_labeling_training_set other; // the default features: classical and HKS too
  BOOST_CHECK_THROW(other.add_shape(mesh, row_map, boost::make_iterator_property_map(labels.begin(), face_index)),
                    std::invalid_argument);
  BOOST_CHECK_THROW(TS::Face_labeling_training_set(TS::Face_feature_options{false, false, false}), std::invalid_argument);
  // A progress callback that stops the training: no model.
  set.add_shape(mesh, row_map, boost::make_iterator_property_map(labels.begin(), face_index));
  const TS::Face_labeling_model stopped = TS::train_face_labeling_model(
      set, TS::parameters::number_of_trees(5).progress_callback([](std::size_t, std::size_t) { return false; }));
  BOOST_CHECK_EQUAL(stopped.label_count, 0u);
  // A cube of quadrilaterals has no face features.
  Mesh cube;
  CGAL::make_hexahedron(Point(0, 0, 0), Point(1, 0, 0), Point(1, 1, 0), Point(0, 1, 0), Point(0, 1, 1), Point(0, 0, 1),
                        Point(1, 0, 1), Point(1, 1, 1), cube);
  BOOST_CHECK_THROW(features_of(cube, options), std::invalid_argument);
}
