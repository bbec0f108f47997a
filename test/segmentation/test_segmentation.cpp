// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

// The segmentation tools against independent oracles: the Rand index against
// the enumeration of all face pairs, the connected components against a
// breadth-first search, the kd-tree against a brute-force search, the CRF
// against its energy, the features against rigid motions and scaling.

#define BOOST_TEST_MODULE segmentation
#include <boost/test/included/unit_test.hpp>

#include <CGAL/Topological_signatures_3/Segmentation/classical_face_features.h>
#include <CGAL/Topological_signatures_3/Segmentation/crf_face_labeling.h>
#include <CGAL/Topological_signatures_3/Segmentation/face_area_quantiles.h>
#include <CGAL/Topological_signatures_3/Segmentation/face_signatures.h>
#include <CGAL/Topological_signatures_3/Segmentation/knn_face_labeling.h>
#include <CGAL/Topological_signatures_3/Segmentation/segmentation_evaluation.h>

#include "test_meshes.h"

#include <CGAL/Polygon_mesh_processing/orientation.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <queue>
#include <random>
#include <set>
#include <vector>


namespace {

double brute_force_rand_index_error(const std::vector<int>& a, const std::vector<int>& b)
{
  double disagree = 0, pairs = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t j = i + 1; j < a.size(); ++j) {
      pairs += 1;
      disagree += ((a[i] == a[j]) != (b[i] == b[j]));
    }
  return pairs > 0 ? disagree / pairs : 0.;
}

} // namespace

BOOST_AUTO_TEST_SUITE(evaluation)

BOOST_AUTO_TEST_CASE(rand_index_matches_pair_enumeration)
{
  std::mt19937 rng(7);
  for (int trial = 0; trial < 500; ++trial) {
    const std::size_t n = 1 + rng() % 60;
    const int ka = 1 + rng() % 6, kb = 1 + rng() % 6;
    std::vector<int> a(n), b(n);
    for (std::size_t i = 0; i < n; ++i) {
      a[i] = static_cast<int>(rng() % ka) * 17 - 3; // arbitrary ids
      b[i] = (trial % 3 == 0) ? a[i] * 5 + 1 : static_cast<int>(rng() % kb);
    }
    const double expected = brute_force_rand_index_error(a, b);
    BOOST_CHECK_SMALL(TS::rand_index_error(a, b) - expected, 1e-12);
    if (trial % 3 == 0) BOOST_CHECK_EQUAL(TS::rand_index_error(a, b), 0.); // a renaming of segments
  }
  // Closed form: one segment against all singletons disagrees on every pair.
  std::vector<int> one(10, 4), all(10);
  for (int i = 0; i < 10; ++i) all[i] = i;
  BOOST_CHECK_EQUAL(TS::rand_index_error(one, all), 1.);
  BOOST_CHECK_THROW(TS::rand_index_error(one, std::vector<int>(3)), std::invalid_argument);
  // Against several references: the mean of the errors, here 1 and 0.
  BOOST_CHECK_EQUAL(TS::mean_rand_index_error(one, std::vector<std::vector<int> >{all, one}), 0.5);
  BOOST_CHECK_THROW(TS::mean_rand_index_error(one, std::vector<std::vector<int> >{}), std::invalid_argument);
}

BOOST_AUTO_TEST_CASE(components_match_breadth_first_search)
{
  std::mt19937 rng(11);
  for (int trial = 0; trial < 200; ++trial) {
    const std::size_t n = 1 + rng() % 40;
    std::vector<int> labels(n);
    for (int& l : labels) l = rng() % 3;
    std::vector<std::pair<std::size_t, std::size_t> > edges;
    for (std::size_t e = 0; e < 2 * n; ++e) edges.emplace_back(rng() % n, rng() % n);
    const std::vector<std::size_t> segments = TS::label_connected_components(labels, edges);
    // Oracle: BFS over edges of equal label.
    std::vector<std::vector<std::size_t> > adjacent(n);
    for (const auto& e : edges)
      if (labels[e.first] == labels[e.second]) {
        adjacent[e.first].push_back(e.second);
        adjacent[e.second].push_back(e.first);
      }
    std::vector<std::size_t> component(n, n);
    std::size_t count = 0;
    for (std::size_t s = 0; s < n; ++s) {
      if (component[s] != n) continue;
      std::queue<std::size_t> q;
      q.push(s);
      component[s] = count;
      while (!q.empty()) {
        const std::size_t x = q.front();
        q.pop();
        for (std::size_t y : adjacent[x])
          if (component[y] == n) {
            component[y] = count;
            q.push(y);
          }
      }
      ++count;
    }
    // Same partition, and ids numbered by smallest face: then they are equal.
    BOOST_CHECK(segments == component);
  }
}

BOOST_AUTO_TEST_CASE(accuracy_is_area_weighted)
{
  const std::vector<int> truth{0, 1, 1, 2}, predicted{0, 1, 2, 2};
  BOOST_CHECK_CLOSE(TS::labeling_accuracy(predicted, truth, std::vector<double>{1, 2, 3, 4}), 0.7, 1e-9);
  BOOST_CHECK_CLOSE(TS::labeling_accuracy(predicted, truth, std::vector<double>(4, 0.)), 0.75, 1e-9);
  // A NaN area (a NaN coordinate) is an error, not a silent fall back to counting faces.
  BOOST_CHECK_THROW(TS::labeling_accuracy(predicted, truth, std::vector<double>{1, std::nan(""), 3, 4}),
                    std::invalid_argument);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(nearest_neighbours)

BOOST_AUTO_TEST_CASE(kd_tree_matches_brute_force)
{
  std::mt19937 rng(3);
  for (int trial = 0; trial < 80; ++trial) {
    const bool chebyshev = trial >= 40;
    const std::size_t d = 1 + rng() % 10, n = 1 + rng() % 500, k = 1 + rng() % 120;
    std::vector<double> points(n * d);
    // Coarse coordinates on half the trials: many exact ties.
    for (double& x : points) x = (trial % 2) ? double(rng() % 4) : std::uniform_real_distribution<double>(0, 1)(rng);
    const TS::Knn_index index(points, d, chebyshev ? TS::Knn_metric::chebyshev : TS::Knn_metric::euclidean);
    for (int q = 0; q < 20; ++q) {
      std::vector<double> query(d);
      for (double& x : query) x = (trial % 2) ? double(rng() % 4) : std::uniform_real_distribution<double>(0, 1)(rng);
      std::vector<std::pair<double, std::size_t> > all;
      for (std::size_t p = 0; p < n; ++p) {
        double dist = 0;
        for (std::size_t a = 0; a < d; ++a) {
          const double t = std::abs(points[p * d + a] - query[a]);
          dist = chebyshev ? (std::max)(dist, t) : dist + t * t;
        }
        all.emplace_back(dist, p);
      }
      std::sort(all.begin(), all.end());
      std::vector<std::size_t> expected;
      for (std::size_t i = 0; i < (std::min)(k, n); ++i) expected.push_back(all[i].second);
      BOOST_CHECK(index.nearest(query.data(), k) == expected);
    }
  }
}

BOOST_AUTO_TEST_CASE(kd_tree_balls_match_brute_force)
{
  // The balls of the classical features: closed, each point once.
  std::mt19937 rng(5);
  for (int trial = 0; trial < 40; ++trial) {
    const std::size_t n = 1 + rng() % 2000;
    const bool coarse = trial % 2; // integer coordinates: points exactly on the sphere
    std::vector<double> points(3 * n);
    for (double& x : points) x = coarse ? double(rng() % 6) : std::uniform_real_distribution<double>(0, 1)(rng);
    TS::internal::Kd_tree<3> tree;
    tree.build(n, 3, 8, [&](std::size_t i, std::size_t a) { return points[3 * i + a]; });
    for (int q = 0; q < 20; ++q) {
      double query[3];
      for (double& x : query) x = coarse ? double(rng() % 6) : std::uniform_real_distribution<double>(0, 1)(rng);
      const double radius = coarse ? double(1 + rng() % 3) : std::uniform_real_distribution<double>(0, 0.5)(rng);
      std::vector<std::size_t> expected, found;
      for (std::size_t p = 0; p < n; ++p) {
        double d2 = 0;
        for (int a = 0; a < 3; ++a) d2 += (points[3 * p + a] - query[a]) * (points[3 * p + a] - query[a]);
        if (d2 <= radius * radius) expected.push_back(p);
      }
      tree.ball(query, radius, found);
      std::sort(found.begin(), found.end());
      BOOST_CHECK(found == expected);
    }
  }
}

BOOST_AUTO_TEST_CASE(majority_label)
{
  // Points on a line: 0..9 labelled 0, 10..19 labelled 1.
  std::vector<double> points;
  std::vector<std::size_t> labels;
  for (int i = 0; i < 20; ++i) {
    points.push_back(i);
    labels.push_back(i < 10 ? 0 : 1);
  }
  const TS::Knn_index index(points, 1);
  const std::vector<std::size_t> result = TS::knn_labels(index, labels, std::vector<double>{0., 8.4, 11., 19.}, 1, 5);
  BOOST_CHECK(result == (std::vector<std::size_t>{0, 0, 1, 1}));
  // 8.4: neighbours 8, 9, 7, 10, 6: three of label 0.
}

BOOST_AUTO_TEST_CASE(chebyshev_and_euclidean_neighbours_differ)
{
  // From the origin: (0.9, 0.9) is nearer than (1.2, 0) in the infinity norm, farther in the Euclidean one.
  const std::vector<double> points{0.9, 0.9, 1.2, 0.};
  const double origin[2] = {0., 0.};
  BOOST_CHECK(TS::Knn_index(points, 2, TS::Knn_metric::chebyshev).nearest(origin, 1) == std::vector<std::size_t>{0});
  BOOST_CHECK(TS::Knn_index(points, 2, TS::Knn_metric::euclidean).nearest(origin, 1) == std::vector<std::size_t>{1});
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(crf)

double energy(const std::vector<double>& p, std::size_t labels, const TS::Face_adjacency& a, double smoothness,
              const std::vector<std::size_t>& x)
{
  double mean_area = 0;
  for (double s : a.face_areas) mean_area += s;
  mean_area /= double(a.face_areas.size());
  double e = 0;
  for (std::size_t f = 0; f < x.size(); ++f)
    e += a.face_areas[f] / mean_area * -std::log((std::max)(p[f * labels + x[f]], 1e-6));
  for (std::size_t i = 0; i < a.edges.size(); ++i)
    if (x[a.edges[i].first] != x[a.edges[i].second]) e += smoothness * a.weights[i];
  return e;
}

BOOST_AUTO_TEST_CASE(edges_of_zero_area_faces_are_as_dear_to_cut_as_flat_ones)
{
  const Mesh m = unit_square_with_sliver();
  const TS::Face_adjacency adjacency = TS::face_adjacency(m);
  BOOST_REQUIRE_EQUAL(adjacency.edges.size(), 4u); // a-e and e-b by the sliver, e-c, a-c
  BOOST_CHECK_EQUAL(adjacency.face_areas[3], 0.);
  // Per unit length, the weight of every edge, flat ones and the sliver's
  // alike: -log(0.01).  The lengths in face_adjacency()'s order: the interior edges.
  std::vector<double> lengths;
  for (auto e : m.edges())
    if (!m.is_border(e)) lengths.push_back(std::sqrt(CGAL::squared_distance(m.point(m.source(m.halfedge(e))),
                                                                            m.point(m.target(m.halfedge(e))))));
  BOOST_REQUIRE_EQUAL(lengths.size(), 4u);
  const double mean = (lengths[0] + lengths[1] + lengths[2] + lengths[3]) / 4;
  for (std::size_t i = 0; i < 4; ++i)
    BOOST_CHECK_CLOSE(adjacency.weights[i] * mean / lengths[i], -std::log(0.01), 1e-9);
}

BOOST_AUTO_TEST_CASE(alpha_expansion_lowers_the_energy)
{
  const Mesh mesh = read(data("sphere.off"));
  const TS::Face_adjacency a = TS::face_adjacency(mesh);
  BOOST_CHECK_EQUAL(a.edges.size(), mesh.number_of_edges()); // closed mesh: every edge between two faces
  for (double w : a.weights) BOOST_CHECK(w >= 0);
  std::mt19937 rng(5);
  const std::size_t labels = 3, nf = mesh.number_of_faces();
  std::vector<double> p(nf * labels);
  for (std::size_t f = 0; f < nf; ++f) {
    double sum = 0;
    for (std::size_t l = 0; l < labels; ++l) sum += (p[f * labels + l] = 0.05 + std::uniform_real_distribution<double>(0, 1)(rng));
    for (std::size_t l = 0; l < labels; ++l) p[f * labels + l] /= sum;
  }
  const std::vector<std::size_t> argmax = TS::crf_face_labeling(p, labels, a, 0.);
  for (std::size_t f = 0; f < nf; ++f)
    for (std::size_t l = 0; l < labels; ++l) BOOST_CHECK(p[f * labels + argmax[f]] >= p[f * labels + l]);
  for (double smoothness : {0.1, 1., 10.}) {
    const std::vector<std::size_t> x = TS::crf_face_labeling(p, labels, a, smoothness);
    BOOST_CHECK(energy(p, labels, a, smoothness, x) <= energy(p, labels, a, smoothness, argmax) + 1e-9);
    // No single-face change lowers the energy (alpha-expansion's local optimum is stronger).
    const double e = energy(p, labels, a, smoothness, x);
    for (std::size_t f = 0; f < nf; f += 7) {
      std::vector<std::size_t> y = x;
      for (std::size_t l = 0; l < labels; ++l) {
        y[f] = l;
        BOOST_CHECK(energy(p, labels, a, smoothness, y) >= e - 1e-9);
      }
    }
  }
  // A huge weight on a connected mesh: one label everywhere.
  const std::vector<std::size_t> flat = TS::crf_face_labeling(p, labels, a, 1e6);
  BOOST_CHECK(std::all_of(flat.begin(), flat.end(), [&](std::size_t l) { return l == flat[0]; }));
  // Inputs that do not fit together, or are not numbers: refused.
  BOOST_CHECK_THROW(TS::crf_face_labeling(p, labels, a, -1.), std::invalid_argument);
  BOOST_CHECK_THROW(TS::crf_face_labeling(p, labels, a, std::nan("")), std::invalid_argument);
  std::vector<double> q = p;
  q[5] = std::nan("");
  BOOST_CHECK_THROW(TS::crf_face_labeling(q, labels, a, 1.), std::invalid_argument);
  q[5] = 1.5;
  BOOST_CHECK_THROW(TS::crf_face_labeling(q, labels, a, 1.), std::invalid_argument);
  TS::Face_adjacency b = a;
  b.weights.pop_back();
  BOOST_CHECK_THROW(TS::crf_face_labeling(p, labels, b, 1.), std::invalid_argument);
  b = a;
  b.edges[3].second = nf;
  BOOST_CHECK_THROW(TS::crf_face_labeling(p, labels, b, 1.), std::invalid_argument);
  b = a;
  b.weights[2] = -1;
  BOOST_CHECK_THROW(TS::crf_face_labeling(p, labels, b, 1.), std::invalid_argument);
}

BOOST_AUTO_TEST_CASE(tetrahedron_edge_weights)
{
  // The corner tetrahedron (0,0,0), e_x, e_y, e_z: 3 edges of length 1 on the
  // axes, exterior dihedral angle pi/2; 3 of length sqrt 2 around the slanted
  // face, exterior angle pi - acos(1/sqrt 3).  The file's faces turn inwards,
  // so every edge looks concave; reversed, every edge is convex (theta / 5).
  Mesh mesh = read(data("tetrahedron.off"));
  // Areas and normals are those of triangles: a quad mesh is refused.
  BOOST_CHECK_THROW(TS::face_adjacency(read(data("torus_quad.off"))), std::invalid_argument);
  const double mean_length = (3 + 3 * std::sqrt(2.)) / 6;
  auto expected = [&](double length, double theta, bool convex) {
    return -std::log(theta / (convex ? 5 : 1) / CGAL_PI) * length / mean_length;
  };
  for (bool convex : {false, true}) {
    if (convex) CGAL::Polygon_mesh_processing::reverse_face_orientations(mesh);
    const TS::Face_adjacency a = TS::face_adjacency(mesh);
    BOOST_REQUIRE_EQUAL(a.edges.size(), 6u);
    std::multiset<double> got(a.weights.begin(), a.weights.end()), want;
    for (int i = 0; i < 3; ++i) {
      want.insert(expected(1, CGAL_PI / 2, convex));
      want.insert(expected(std::sqrt(2.), CGAL_PI - std::acos(1 / std::sqrt(3.)), convex));
    }
    auto g = got.begin();
    for (double w : want) BOOST_CHECK_CLOSE(*g++, w, 1e-9);
    for (double area : a.face_areas) BOOST_CHECK(std::abs(area - 0.5) < 1e-12 || std::abs(area - std::sqrt(3.) / 2) < 1e-12);
  }
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(features)

BOOST_AUTO_TEST_CASE(face_signature_is_the_vertex_mean)
{
  const Mesh mesh = read(data("tetrahedron.off"));
  std::vector<std::vector<double> > vertex(mesh.number_of_vertices()), face(mesh.number_of_faces());
  for (std::size_t v = 0; v < vertex.size(); ++v) vertex[v] = {double(v), double(v * v)};
  TS::face_signatures(mesh, CGAL::make_property_map(vertex), CGAL::make_property_map(face));
  for (Mesh::Face_index f : mesh.faces()) {
    double s0 = 0, s1 = 0;
    for (Mesh::Vertex_index v : vertices_around_face(mesh.halfedge(f), mesh)) {
      s0 += double(v);
      s1 += double(v) * double(v);
    }
    BOOST_CHECK_CLOSE(face[f][0], s0 / 3, 1e-12);
    BOOST_CHECK_CLOSE(face[f][1], s1 / 3, 1e-12);
  }
}

// The area quantiles against their definition, face by face (the area of the
// faces of smaller value plus half of those of equal value), with many ties.
BOOST_AUTO_TEST_CASE(area_quantiles_match_their_definition)
{
  const Mesh mesh = read(data("elephant.off"));
  std::vector<double> area(mesh.number_of_faces());
  double total = 0;
  for (Mesh::Face_index f : mesh.faces()) {
    const Mesh::Halfedge_index h = mesh.halfedge(f);
    const Point a = mesh.point(mesh.source(h)), b = mesh.point(mesh.target(h)), c = mesh.point(mesh.target(mesh.next(h)));
    area[f] = std::sqrt(CGAL::cross_product(b - a, c - a).squared_length()) / 2;
    total += area[f];
  }
  std::mt19937 rng(11);
  std::vector<std::vector<double> > raw(mesh.number_of_faces());
  for (auto& x : raw) x = {double(rng() % 37), std::ldexp(double(rng()), -20), -double(rng() % 5)};
  std::vector<std::vector<double> > q = raw;
  TS::face_area_quantiles(mesh, CGAL::make_property_map(q));
  for (std::size_t c = 0; c < 3; ++c) {
    double low = 1, high = 0;
    for (std::size_t f = 0; f < raw.size(); ++f) {
      double below = 0, equal = 0;
      for (std::size_t g = 0; g < raw.size(); ++g) {
        if (raw[g][c] < raw[f][c]) below += area[g];
        if (raw[g][c] == raw[f][c]) equal += area[g];
      }
      BOOST_REQUIRE_SMALL(q[f][c] - (below + equal / 2) / total, 1e-12);
      low = std::min(low, q[f][c]);
      high = std::max(high, q[f][c]);
    }
    BOOST_CHECK(low > 0 && high < 1);
  }
}

// Unchanged by an increasing transformation of the values (here the log
// scaling of a signature after a scaling of the mesh), and by scaling the mesh.
BOOST_AUTO_TEST_CASE(area_quantiles_are_invariant)
{
  const Mesh mesh = read(data("elephant.off"));
  Mesh scaled = mesh;
  for (Mesh::Vertex_index v : scaled.vertices()) scaled.point(v) = CGAL::ORIGIN + 4.5 * (mesh.point(v) - CGAL::ORIGIN);
  std::mt19937 rng(5);
  std::vector<std::vector<double> > a(mesh.number_of_faces()), b;
  for (auto& x : a) x = {double(rng() % 1000) / 7, double(rng() % 50)};
  b = a;
  for (auto& x : b)
    for (double& y : x) y = std::log1p(3.2 * y);
  TS::face_area_quantiles(mesh, CGAL::make_property_map(a));
  TS::face_area_quantiles(scaled, CGAL::make_property_map(b));
  for (std::size_t f = 0; f < a.size(); ++f)
    for (std::size_t c = 0; c < 2; ++c) BOOST_REQUIRE_SMALL(a[f][c] - b[f][c], 1e-12);
}

// A constant component is at the middle of the area everywhere; the empty
// vectors of a mesh stay empty.
BOOST_AUTO_TEST_CASE(area_quantiles_of_a_constant)
{
  const Mesh mesh = read(data("elephant.off"));
  std::vector<std::vector<double> > v(mesh.number_of_faces(), std::vector<double>{-3.25});
  TS::face_area_quantiles(mesh, CGAL::make_property_map(v));
  for (const auto& x : v) BOOST_REQUIRE_SMALL(x.at(0) - 0.5, 1e-12);
  std::vector<std::vector<double> > none(mesh.number_of_faces());
  TS::face_area_quantiles(mesh, CGAL::make_property_map(none));
  for (const auto& x : none) BOOST_REQUIRE(x.empty());
}

BOOST_AUTO_TEST_CASE(area_quantiles_refuse_bad_values)
{
  const Mesh mesh = read(data("tetrahedron.off"));
  std::vector<std::vector<double> > v(mesh.number_of_faces(), std::vector<double>{1., 2.});
  v[2] = {1.};
  BOOST_CHECK_THROW(TS::face_area_quantiles(mesh, CGAL::make_property_map(v)), std::invalid_argument);
  v[2] = {1., std::nan("")};
  BOOST_CHECK_THROW(TS::face_area_quantiles(mesh, CGAL::make_property_map(v)), std::invalid_argument);
  v[2] = {1., std::numeric_limits<double>::infinity()};
  BOOST_CHECK_THROW(TS::face_area_quantiles(mesh, CGAL::make_property_map(v)), std::invalid_argument);
  v[0] = {1.};
  v[2] = {1., 2.};
  BOOST_CHECK_THROW(TS::face_area_quantiles(mesh, CGAL::make_property_map(v)), std::invalid_argument);
  v[0] = {1., 2.};
  Mesh flat = mesh;
  for (Mesh::Vertex_index w : flat.vertices()) flat.point(w) = Point(0, 0, 0);
  v[2] = {1., 2.};
  BOOST_CHECK_THROW(TS::face_area_quantiles(flat, CGAL::make_property_map(v)), std::invalid_argument);
}

BOOST_AUTO_TEST_CASE(invariant_under_rigid_motion_and_scaling)
{
  const Mesh mesh = read(data("elephant.off"));
  Mesh moved = mesh;
  // A rotation about a generic axis, a translation and a scaling by 7.3.
  const double c = std::cos(0.7), s = std::sin(0.7);
  for (Mesh::Vertex_index v : moved.vertices()) {
    const K::Point_3 p = mesh.point(v);
    const double x = c * p.x() - s * p.z(), z = s * p.x() + c * p.z(), y = p.y();
    const double y2 = c * y - s * z, z2 = s * y + c * z;
    moved.point(v) = K::Point_3(7.3 * x + 3, 7.3 * y2 - 1, 7.3 * z2 + 2);
  }
  const TS::Classical_face_feature_options options;
  const std::vector<std::string> names = TS::classical_face_feature_names(options);
  const std::vector<double> f = TS::classical_face_features(mesh, options), g = TS::classical_face_features(moved, options);
  const std::size_t nf = mesh.number_of_faces(), columns = names.size();
  BOOST_REQUIRE_EQUAL(f.size(), nf * columns);
  BOOST_REQUIRE_EQUAL(g.size(), nf * columns);
  for (double x : f) BOOST_REQUIRE(std::isfinite(x));
  // Per column: the mean absolute difference is tiny against the column's
  // spread (a neighbour exactly on a ball's boundary may flip with rounding).
  for (std::size_t col = 0; col < columns; ++col) {
    double difference = 0, low = f[col], high = f[col];
    for (std::size_t r = 0; r < nf; ++r) {
      difference += std::abs(f[r * columns + col] - g[r * columns + col]) / double(nf);
      low = (std::min)(low, f[r * columns + col]);
      high = (std::max)(high, f[r * columns + col]);
    }
    BOOST_TEST_MESSAGE(names[col] << ": range " << low << " .. " << high << ", mean difference " << difference);
    BOOST_CHECK_MESSAGE(high > low, names[col] << " is constant");
    // CGAL's SDF cuts its rays at a length from the axis-aligned bounding box,
    // which a rotation changes: a looser bound there.
    const double tolerance = names[col].compare(0, 3, "sdf") == 0 ? 0.02 : 1e-3;
    BOOST_CHECK_MESSAGE(difference <= tolerance * (high - low), names[col] << " changes under a similarity: " << difference);
  }
  // The names: unique.
  BOOST_CHECK_EQUAL(std::set<std::string>(names.begin(), names.end()).size(), names.size());
}

BOOST_AUTO_TEST_CASE(average_geodesic_distance_per_component)
{
  // Two copies of a mesh in one (the same place, separate vertices): each
  // copy's average geodesic distance is that of the mesh alone with half the
  // sources, divided by sqrt(2) (the area doubles); agd/min is unchanged.
  const Mesh mesh = read(data("elephant.off"));
  Mesh doubled = mesh;
  const std::size_t nv = mesh.number_of_vertices(), nf = mesh.number_of_faces();
  for (Mesh::Vertex_index v : mesh.vertices()) doubled.add_vertex(mesh.point(v));
  for (Mesh::Face_index f : mesh.faces()) {
    std::vector<Mesh::Vertex_index> corners;
    for (Mesh::Vertex_index v : vertices_around_face(mesh.halfedge(f), mesh))
      corners.push_back(Mesh::Vertex_index(static_cast<Mesh::size_type>(std::size_t(v) + nv)));
    BOOST_REQUIRE(doubled.add_face(corners) != Mesh::null_face());
  }
  TS::Classical_face_feature_options alone, both;
  alone.geodesic_sources = 16;
  both.geodesic_sources = 32;
  const std::vector<std::string> names = TS::classical_face_feature_names(alone);
  const std::size_t columns = names.size();
  const std::size_t agd = std::find(names.begin(), names.end(), "agd") - names.begin();
  BOOST_REQUIRE(agd + 1 < columns && names[agd + 1] == "agd/min");
  const std::vector<double> f = TS::classical_face_features(mesh, alone), g = TS::classical_face_features(doubled, both);
  BOOST_REQUIRE_EQUAL(g.size(), 2 * nf * columns);
  for (std::size_t copy = 0; copy < 2; ++copy)
    for (std::size_t r = 0; r < nf; ++r) {
      const double* single = &f[r * columns];
      const double* in_two = &g[(copy * nf + r) * columns];
      BOOST_REQUIRE_CLOSE(in_two[agd] * std::sqrt(2.), single[agd], 1e-9);
      BOOST_REQUIRE_CLOSE(in_two[agd + 1], single[agd + 1], 1e-9);
    }
  // More components than sources: each still gets one.
  TS::Classical_face_feature_options one;
  one.geodesic_sources = 1;
  const std::vector<double> h = TS::classical_face_features(doubled, one);
  for (std::size_t r = 0; r < 2 * nf; ++r) BOOST_REQUIRE(h[r * columns + agd] > 0);
}

BOOST_AUTO_TEST_CASE(sphere_curvature_and_pca)
{
  // On a sphere every point is alike: k1 ~ k2 ~ 1/R (times the radius used),
  // negative (convex with outward normals, in Monge's convention).
  const Mesh mesh = read(data("sphere.off"));
  const TS::Classical_face_feature_options options;
  const std::vector<std::string> names = TS::classical_face_feature_names(options);
  const std::vector<double> f = TS::classical_face_features(mesh, options);
  const std::size_t columns = names.size();
  // sqrt(area) = sqrt(4 pi) R: a radius fraction r is r sqrt(4 pi) R, so k * radius = r sqrt(4 pi).
  const std::size_t k1_col = std::find(names.begin(), names.end(), "k1@0.100") - names.begin();
  BOOST_REQUIRE(k1_col < columns);
  for (std::size_t r = 0; r < mesh.number_of_faces(); ++r) {
    // (A quadratic fitted to a wide cap of a coarse sphere overestimates a little.)
    BOOST_CHECK_CLOSE(f[r * columns + k1_col], -0.1 * std::sqrt(4 * CGAL_PI), 20.);
    BOOST_CHECK_CLOSE(f[r * columns + k1_col + 1], -0.1 * std::sqrt(4 * CGAL_PI), 20.);
    BOOST_CHECK(f[r * columns + k1_col] >= f[r * columns + k1_col + 1]);
  }
}

BOOST_AUTO_TEST_SUITE_END()
