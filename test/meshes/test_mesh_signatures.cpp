// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

// The package on CGAL meshes: invariances (rigid motion, vertex permutation),
// genericity (Surface_mesh and Polyhedron_3), the distance backends against
// closed forms, the property-map drivers, and every degenerate input.

#define BOOST_TEST_MODULE mesh_signatures
#include <boost/test/included/unit_test.hpp>

#include <CGAL/Topological_signatures_3.h>

#include "test_meshes.h"

#include <CGAL/Aff_transformation_3.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/boost/graph/copy_face_graph.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <map>
#include <memory>
#include <numeric>
#include <random>
#include <string>
#include <vector>

typedef CGAL::Polyhedron_3<K> Polyhedron;
const double inf = std::numeric_limits<double>::infinity();

const std::string hand = std::string(TOPOSIG_EXAMPLE_DATA) + "/hand.off";

std::vector<double> signature(const Mesh& m, Vertex v)
{
  std::vector<double> s;
  TS::vertex_signature(m, v, std::back_inserter(s));
  return s;
}

std::vector<std::pair<double, double> > points_of(const TS::Persistence_diagram& d)
{
  std::vector<std::pair<double, double> > p;
  for (const auto& q : d) p.emplace_back(q.birth, q.death);
  std::sort(p.begin(), p.end());
  return p;
}

// The sorted points of a diagram as one list of numbers: birth, death, birth, ...
std::vector<double> flat_points(const TS::Persistence_diagram& d)
{
  std::vector<double> f;
  for (const auto& p : points_of(d)) {
    f.push_back(p.first);
    f.push_back(p.second);
  }
  return f;
}

bool relatively_close(double a, double b, double tolerance)
{
  if (a == b) return true;
  return std::abs(a - b) <= tolerance * std::max({1.0, std::abs(a), std::abs(b)});
}

template <typename Range>
void check_close(const Range& a, const Range& b, double tolerance)
{
  BOOST_REQUIRE_EQUAL(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i)
    BOOST_REQUIRE_MESSAGE(relatively_close(a[i], b[i], tolerance), "component " << i << ": " << a[i] << " vs " << b[i]);
}

// Unit icosphere: the icosahedron with each triangle split in four, `levels` times.
Mesh icosphere(int levels)
{
  const double t = (1 + std::sqrt(5.0)) / 2;
  std::vector<std::array<double, 3> > p = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                                           {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  std::vector<std::array<std::size_t, 3> > f = {{0, 11, 5}, {0, 5, 1}, {0, 1, 7}, {0, 7, 10}, {0, 10, 11},
                                                {1, 5, 9}, {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                                {3, 9, 4}, {3, 4, 2}, {3, 2, 6}, {3, 6, 8}, {3, 8, 9},
                                                {4, 9, 5}, {2, 4, 11}, {6, 2, 10}, {8, 6, 7}, {9, 8, 1}};
  for (int l = 0; l < levels; ++l) {
    std::map<std::pair<std::size_t, std::size_t>, std::size_t> middle;
    auto mid = [&](std::size_t a, std::size_t b) {
      auto key = std::make_pair(std::min(a, b), std::max(a, b));
      auto it = middle.find(key);
      if (it != middle.end()) return it->second;
      p.push_back({(p[a][0] + p[b][0]) / 2, (p[a][1] + p[b][1]) / 2, (p[a][2] + p[b][2]) / 2});
      return middle[key] = p.size() - 1;
    };
    std::vector<std::array<std::size_t, 3> > g;
    for (auto& tri : f) {
      std::size_t a = mid(tri[0], tri[1]), b = mid(tri[1], tri[2]), c = mid(tri[2], tri[0]);
      g.push_back({tri[0], a, c});
      g.push_back({tri[1], b, a});
      g.push_back({tri[2], c, b});
      g.push_back({a, b, c});
    }
    f.swap(g);
  }
  Mesh m;
  for (auto& q : p) {
    const double r = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2]);
    m.add_vertex(Point(q[0] / r, q[1] / r, q[2] / r));
  }
  for (auto& tri : f) m.add_face(Vertex(tri[0]), Vertex(tri[1]), Vertex(tri[2]));
  return m;
}

// A flat n x n grid of unit square [0,1]^2, each cell split along a diagonal.
Mesh flat_square(int n)
{
  Mesh m;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j) m.add_vertex(Point(double(i) / n, double(j) / n, 0));
  auto v = [n](int i, int j) { return Vertex(i * (n + 1) + j); };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      if ((i + j) % 2) {
        m.add_face(v(i, j), v(i + 1, j), v(i + 1, j + 1));
        m.add_face(v(i, j), v(i + 1, j + 1), v(i, j + 1));
      } else {
        m.add_face(v(i, j), v(i + 1, j), v(i, j + 1));
        m.add_face(v(i + 1, j), v(i + 1, j + 1), v(i, j + 1));
      }
    }
  return m;
}

std::vector<double> distances(const Mesh& m, Vertex s, int backend)
{
  std::vector<double> d(m.number_of_vertices());
  auto map = boost::make_iterator_property_map(d.begin(), get(boost::vertex_index, m));
  if (backend == 0) TS::geodesic_distances(m, s, map);
  if (backend == 1) TS::geodesic_distances(m, s, map, TS::parameters::distance_backend(TS::Exact_geodesic_distance()));
  if (backend == 2) TS::geodesic_distances(m, s, map, TS::parameters::distance_backend(TS::Heat_method_distance<>()));
  return d;
}

BOOST_AUTO_TEST_SUITE(invariances)

BOOST_AUTO_TEST_CASE(rigid_motion_leaves_signatures_unchanged)
{
  for (const std::string& path : {hand, data("knot.off")}) {
    Mesh m = read(path), moved = read(path);
    // A rotation about a generic axis, then a translation.
    const double a = 0.7, c = std::cos(a), s = std::sin(a);
    const double ux = 0.48, uy = 0.6, uz = 0.64; // unit axis
    CGAL::Aff_transformation_3<K> motion(
        c + ux * ux * (1 - c), ux * uy * (1 - c) - uz * s, ux * uz * (1 - c) + uy * s, 3.5,
        uy * ux * (1 - c) + uz * s, c + uy * uy * (1 - c), uy * uz * (1 - c) - ux * s, -2.25,
        uz * ux * (1 - c) - uy * s, uz * uy * (1 - c) + ux * s, c + uz * uz * (1 - c), 10.0);
    for (Vertex v : moved.vertices()) moved.point(v) = motion(moved.point(v));
    auto sig = get(CGAL::dynamic_vertex_property_t<std::vector<double> >(), m);
    auto sig_moved = get(CGAL::dynamic_vertex_property_t<std::vector<double> >(), moved);
    TS::compute_vertex_signatures(m, sig, TS::parameters::add_eccentricity_term(true));
    TS::compute_vertex_signatures(moved, sig_moved, TS::parameters::add_eccentricity_term(true));
    for (Vertex v : m.vertices()) check_close(get(sig, v), get(sig_moved, v), 1e-9);
  }
}

BOOST_AUTO_TEST_CASE(vertex_permutation_permutes_diagrams_and_signatures)
{
  Mesh m = read(hand);
  const std::size_t n = m.number_of_vertices();
  std::vector<std::size_t> perm(n); // old index -> new index
  std::iota(perm.begin(), perm.end(), 0);
  std::mt19937 rng(5);
  std::shuffle(perm.begin(), perm.end(), rng);
  std::vector<std::size_t> inverse(n);
  for (std::size_t i = 0; i < n; ++i) inverse[perm[i]] = i;
  Mesh p;
  for (std::size_t k = 0; k < n; ++k) p.add_vertex(m.point(Vertex(inverse[k])));
  std::vector<Mesh::Face_index> faces(m.faces().begin(), m.faces().end());
  std::shuffle(faces.begin(), faces.end(), rng);
  for (auto f : faces) {
    std::vector<Vertex> vs;
    for (Vertex v : CGAL::vertices_around_face(m.halfedge(f), m)) vs.push_back(Vertex(perm[v]));
    BOOST_REQUIRE(p.add_face(vs) != Mesh::null_face());
  }
  for (std::size_t trial = 0; trial < 60; ++trial) {
    const Vertex v(rng() % n), pv(perm[v]);
    auto d = TS::vertex_persistence_diagram(m, v), dp = TS::vertex_persistence_diagram(p, pv);
    auto a = points_of(d), b = points_of(dp);
    BOOST_REQUIRE_EQUAL(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
      BOOST_REQUIRE(relatively_close(a[i].first, b[i].first, 1e-12));
      BOOST_REQUIRE(relatively_close(a[i].second, b[i].second, 1e-12));
    }
    // Saddles and peaks are the same vertices, renamed.
    std::vector<std::pair<std::size_t, std::size_t> > ids, pids;
    for (const auto& q : d) ids.emplace_back(q.saddle == q.no_vertex ? q.no_vertex : perm[q.saddle], perm[q.peak]);
    for (const auto& q : dp) pids.emplace_back(q.saddle, q.peak);
    std::sort(ids.begin(), ids.end());
    std::sort(pids.begin(), pids.end());
    BOOST_TEST(ids == pids);
    check_close(signature(m, v), signature(p, pv), 1e-12);
  }
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(genericity)

BOOST_AUTO_TEST_CASE(polyhedron_gives_the_surface_mesh_results)
{
  Mesh m = read(hand);
  Polyhedron poly;
  BOOST_REQUIRE(CGAL::IO::read_polygon_mesh(hand, poly)); // the file's vertex order, as in m
  std::vector<Polyhedron::Vertex_handle> pv;
  for (auto v : vertices(poly)) pv.push_back(v);
  for (std::size_t i : {0u, 17u, 600u, 1196u}) {
    check_close(signature(m, Vertex(i)), [&] {
      std::vector<double> s;
      TS::vertex_signature(poly, pv[i], std::back_inserter(s));
      return s;
    }(), 1e-12);
  }
  // The other backends work on a Polyhedron_3 too.
  auto np_exact = TS::parameters::distance_backend(TS::Exact_geodesic_distance());
  auto np_heat = TS::parameters::distance_backend(TS::Heat_method_distance<CGAL::Heat_method_3::Direct>());
  check_close(flat_points(TS::vertex_persistence_diagram(poly, pv[5], np_exact)),
              flat_points(TS::vertex_persistence_diagram(m, Vertex(5), np_exact)), 1e-12);
  BOOST_TEST(!TS::vertex_persistence_diagram(poly, pv[5], np_heat).empty());
}

BOOST_AUTO_TEST_CASE(drivers_fill_property_maps)
{
  Mesh m = read(hand);
  std::vector<Vertex> base = {Vertex(3), Vertex(100), Vertex(999)};
  auto diagrams = m.add_property_map<Vertex, TS::Persistence_diagram>("v:diagram").first;
  auto signatures = m.add_property_map<Vertex, std::vector<double> >("v:signature").first;
  TS::compute_vertex_persistence_diagrams(m, diagrams, TS::parameters::base_vertices(base));
  TS::compute_vertex_signatures(m, signatures, TS::parameters::base_vertices(base).signature_dimension(7));
  for (Vertex v : m.vertices()) {
    const bool is_base = std::find(base.begin(), base.end(), v) != base.end();
    BOOST_TEST(get(diagrams, v).empty() == !is_base);
    BOOST_TEST(get(signatures, v).empty() == !is_base);
    if (!is_base) continue;
    BOOST_TEST((get(diagrams, v) == TS::vertex_persistence_diagram(m, v)));
    std::vector<double> s;
    TS::signature_vector(get(diagrams, v), std::back_inserter(s), TS::parameters::signature_dimension(7));
    BOOST_TEST(get(signatures, v) == s, boost::test_tools::per_element());
    // Exactly one essential point, at the eccentricity of v.
    std::vector<double> d = distances(m, v, 0);
    std::size_t essential = 0;
    for (const auto& p : get(diagrams, v))
      if (p.is_essential()) {
        ++essential;
        BOOST_TEST(p.birth == *std::max_element(d.begin(), d.end()));
      }
    BOOST_TEST(essential == 1u);
  }
}

BOOST_AUTO_TEST_CASE(edge_weight_map_is_used)
{
  Mesh m = read(hand);
  auto unit = boost::make_static_property_map<Mesh::Edge_index>(1.0);
  auto d = TS::vertex_persistence_diagram(m, Vertex(0), TS::parameters::edge_weight_map(unit));
  for (const auto& p : d) { // hop counts
    BOOST_TEST(p.birth == std::floor(p.birth));
    if (!p.is_essential()) BOOST_TEST(p.death == std::floor(p.death));
  }
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(backends)

BOOST_AUTO_TEST_CASE(exact_is_euclidean_on_a_flat_square)
{
  Mesh m = flat_square(12);
  for (Vertex s : {Vertex(0), Vertex(50), Vertex(84)}) {
    auto d = distances(m, s, 1);
    for (Vertex v : m.vertices())
      BOOST_TEST(d[v] == std::sqrt(CGAL::squared_distance(m.point(s), m.point(v))), boost::test_tools::tolerance(1e-9));
    // Dijkstra never underestimates; the heat method, on this coarse grid, stays
    // within 10 % of the diameter (its largest errors are at the boundary).
    auto dj = distances(m, s, 0), h = distances(m, s, 2);
    for (Vertex v : m.vertices()) {
      BOOST_TEST(dj[v] >= d[v] - 1e-12);
      BOOST_TEST(std::abs(h[v] - d[v]) <= 0.1 * std::sqrt(2.0));
    }
  }
}

BOOST_AUTO_TEST_CASE(backends_against_great_circles_on_a_fine_sphere)
{
  Mesh m = icosphere(4); // 2,562 vertices
  BOOST_REQUIRE_EQUAL(m.number_of_vertices(), 2562u);
  const Vertex s(0);
  auto dj = distances(m, s, 0), ex = distances(m, s, 1), ht = distances(m, s, 2);
  double dijkstra_max = 0, exact_max = 0, heat_max = 0, heat_mean = 0;
  for (Vertex v : m.vertices()) {
    const Point &p = m.point(s), &q = m.point(v);
    const double g = std::acos(std::max(-1.0, std::min(1.0, p.x() * q.x() + p.y() * q.y() + p.z() * q.z())));
    BOOST_TEST(dj[v] >= ex[v] - 1e-12); // the 1-skeleton only adds detours
    dijkstra_max = std::max(dijkstra_max, dj[v] - g);
    exact_max = std::max(exact_max, std::abs(ex[v] - g));
    heat_max = std::max(heat_max, std::abs(ht[v] - g));
    heat_mean += std::abs(ht[v] - g) / m.number_of_vertices();
  }
  BOOST_TEST_MESSAGE("sphere, errors against the great circle: Dijkstra " << dijkstra_max << ", exact " << exact_max
                                                                      << ", heat max " << heat_max << " mean " << heat_mean);
  // Stated tolerances (radius 1, great-circle distances up to pi):
  BOOST_TEST(dijkstra_max > 0.02);   // graph paths zigzag: a visible overestimate
  BOOST_TEST(exact_max < 0.005);     // the polyhedron is inscribed: chordal error only
  BOOST_TEST(heat_max < 0.05);
  BOOST_TEST(heat_mean < 0.02);
}

BOOST_AUTO_TEST_CASE(compact_dijkstra_equals_boost_graph_dijkstra_bit_for_bit)
{
  for (const std::string& path : {hand, data("knot.off"), data("torus_quad.off")}) {
    Mesh m = read(path);
    for (std::size_t k = 0; k < 25; ++k) {
      const Vertex s(static_cast<Mesh::size_type>(k * m.number_of_vertices() / 25));
      std::vector<double> fast(m.number_of_vertices()), reference(m.number_of_vertices());
      auto vim = get(boost::vertex_index, m);
      TS::geodesic_distances(m, s, boost::make_iterator_property_map(fast.begin(), vim));
      TS::geodesic_distances(m, s, boost::make_iterator_property_map(reference.begin(), vim),
                             TS::parameters::distance_backend(TS::Boost_dijkstra_distance()));
      BOOST_REQUIRE(fast == reference); // the same doubles
      BOOST_REQUIRE((TS::vertex_persistence_diagram(m, s) ==
                     TS::vertex_persistence_diagram(m, s, TS::parameters::distance_backend(TS::Boost_dijkstra_distance()))));
    }
  }
}

// The pipeline's diagram comes from the settle record of the compact Dijkstra
// (no sort, earlier neighbours recorded while settling) when no two distances
// tie, and from sorting otherwise.  Both must equal the generic sort-based sweep
// on the same distances, saddles and peaks included; the meshes exercise both.
BOOST_AUTO_TEST_CASE(settle_record_sweep_equals_sorted_sweep)
{
  std::size_t with_ties = 0, without_ties = 0;
  std::vector<Mesh> meshes = {read(hand), read(data("knot.off")), flat_square(12), icosphere(2)};
  for (const Mesh& m : meshes) {
    auto np = TS::parameters::default_values();
    TS::internal::Base_vertex_pipeline<Mesh, decltype(np)> pipeline(m, np);
    TS::internal::Compact_dijkstra_solver solver(pipeline.compact_graph());
    auto vim = get(boost::vertex_index, m);
    for (Vertex s : vertices(m)) {
      solver.run(s);
      (solver.settle_record().has_ties ? with_ties : without_ties) += 1;
      const TS::Persistence_diagram fast = pipeline.diagram(s);
      std::vector<double> d = pipeline.distances(s);
      TS::Persistence_diagram sorted;
      TS::superlevel_persistence_diagram(m, boost::make_iterator_property_map(d.begin(), vim),
                                         std::back_inserter(sorted));
      BOOST_REQUIRE_MESSAGE(fast == sorted, "base vertex " << s);
    }
  }
  BOOST_TEST(with_ties > 0);
  BOOST_TEST(without_ties > 0);
}

// Two tetrahedra apart and an isolated vertex: sources in different components.
Mesh three_components()
{
  Mesh m = read(data("tetrahedron.off"));
  Mesh second = read(data("tetrahedron.off"));
  for (Vertex v : second.vertices()) second.point(v) = second.point(v) + K::Vector_3(5, 0, 0);
  CGAL::copy_face_graph(second, m);
  m.add_vertex(Point(9, 9, 9));
  return m;
}

// Batches of nearby base vertices run together: one heap for up to twelve
// distance fields, label-correcting.  Every lane must hold the doubles of a
// single-source run, whatever the sources: each vertex with its ring (as the
// drivers group them), far apart, repeated, in other components.
BOOST_AUTO_TEST_CASE(multi_source_dijkstra_equals_single_source)
{
  typedef TS::internal::Compact_graph::Index Index;
  std::vector<Mesh> meshes = {read(hand), read(data("knot.off")), flat_square(12), icosphere(2), three_components()};
  std::mt19937 random(11);
  for (const Mesh& m : meshes) {
    auto np = TS::parameters::default_values();
    TS::internal::Base_vertex_pipeline<Mesh, decltype(np)> pipeline(m, np);
    const auto graph = pipeline.compact_graph();
    TS::internal::Compact_dijkstra_solver single(graph);
    TS::internal::Multi_source_dijkstra_solver multi(graph);
    const std::size_t n = graph->number_of_vertices();
    std::vector<double> d;
    auto check = [&](const std::vector<Index>& sources) {
      multi.run(sources.data(), sources.size());
      for (std::size_t k = 0; k < sources.size(); ++k) {
        single(sources[k], d);
        BOOST_REQUIRE_MESSAGE(std::equal(d.begin(), d.end(), multi.lane(k)), "lane " << k << " source " << sources[k]);
      }
    };
    for (std::size_t v = 0; v < n; v += std::max<std::size_t>(1, n / 60)) {
      std::vector<Index> ring(1, static_cast<Index>(v));
      for (Index e = graph->offsets[v]; e < graph->offsets[v + 1]; ++e) ring.push_back(graph->targets[e]);
      ring.resize(std::min(ring.size(), TS::internal::Multi_source_dijkstra_solver::lanes));
      check(ring);
    }
    for (int trial = 0; trial < 20; ++trial) {
      std::vector<Index> far(1 + random() % TS::internal::Multi_source_dijkstra_solver::lanes);
      for (Index& s : far) s = static_cast<Index>(random() % n);
      check(far);
    }
    check({0, 0, static_cast<Index>(n - 1), 0});
    const Index none[1] = {0};
    BOOST_CHECK_THROW(multi.run(none, 0), std::invalid_argument);
    const std::vector<Index> too_many(TS::internal::Multi_source_dijkstra_solver::lanes + 1, 0);
    BOOST_CHECK_THROW(multi.run(too_many.data(), too_many.size()), std::invalid_argument);
    const Index outside[2] = {0, static_cast<Index>(n)};
    BOOST_CHECK_THROW(multi.run(outside, 2), std::invalid_argument);
  }
}

// The drivers' groups: a partition of the base list into groups of at most
// twelve nearby vertices; the batched distances and diagrams equal single runs (the
// settle-record sweep, or the sort when distances tie), saddles and peaks included.
BOOST_AUTO_TEST_CASE(batched_base_vertices_equal_single_runs)
{
  std::vector<Mesh> meshes = {read(hand), read(data("knot.off")), flat_square(12), three_components()};
  for (const Mesh& m : meshes) {
    auto np = TS::parameters::default_values();
    typedef TS::internal::Base_vertex_pipeline<Mesh, decltype(np)> Pipeline;
    Pipeline single(m, np), batched(m, np);
    const std::size_t n = m.number_of_vertices();
    std::vector<std::size_t> list(n);
    for (std::size_t k = 0; k < n; ++k) list[k] = (k * 7) % n; // not the file's order
    list.push_back(list[3]);                                   // a repeated base vertex
    const auto groups = TS::internal::group_base_vertices(*single.compact_graph(), list, Pipeline::batch_size);
    std::vector<int> seen(list.size(), 0);
    for (std::size_t p : groups.positions) seen[p] += 1;
    BOOST_TEST((seen == std::vector<int>(list.size(), 1)));
    for (std::size_t i = 0; i < groups.size(); ++i) {
      const std::size_t begin = groups.offsets[i], count = groups.offsets[i + 1] - begin;
      BOOST_REQUIRE(count >= 1);
      BOOST_REQUIRE(count <= Pipeline::batch_size);
      std::vector<std::size_t> sources;
      for (std::size_t j = 0; j < count; ++j) sources.push_back(list[groups.positions[begin + j]]);
      batched.prepare(sources.data(), count);
      for (std::size_t s : sources) {
        BOOST_REQUIRE(batched.distances(s) == single.distances(s));
        BOOST_REQUIRE_MESSAGE(batched.diagram(s) == single.diagram(s), "base vertex " << s);
      }
    }
    if (n > 100) BOOST_TEST(groups.size() * 8 <= list.size()); // most groups are full on a closed mesh
  }
  const Mesh m = read(hand);
  auto np = TS::parameters::default_values();
  TS::internal::Base_vertex_pipeline<Mesh, decltype(np)> pipeline(m, np);
  const std::vector<std::size_t> list = {5, 9, 5};
  const auto alone = TS::internal::group_base_vertices(*pipeline.compact_graph(), list, 1);
  BOOST_TEST((alone.positions == std::vector<std::size_t>{0, 1, 2}));
  BOOST_TEST(alone.size() == 3u);
  const std::size_t outside[2] = {0, m.number_of_vertices()};
  BOOST_CHECK_THROW(pipeline.prepare(outside, 2), std::invalid_argument);
}

BOOST_AUTO_TEST_CASE(results_do_not_depend_on_the_number_of_threads)
{
  Mesh m = read(data("elephant.off"));
  const std::size_t n = m.number_of_vertices();
  auto vim = get(boost::vertex_index, m);
  std::vector<std::vector<double> > sequential(n), parallel(n), two(n);
  TS::compute_vertex_signatures(m, boost::make_iterator_property_map(sequential.begin(), vim));
  TS::compute_vertex_signatures<CGAL::Parallel_if_available_tag>(m, boost::make_iterator_property_map(parallel.begin(), vim));
  TS::compute_vertex_signatures<CGAL::Parallel_if_available_tag>(m, boost::make_iterator_property_map(two.begin(), vim),
                                                    TS::parameters::number_of_threads(2));
  BOOST_TEST((sequential == parallel));
  BOOST_TEST((sequential == two));
  // The exact and heat backends run in parallel too, one solver per thread (the
  // heat solvers of the threads share one factorization).
  std::vector<Vertex> base;
  // (More base vertices than the grain of the parallel loop, 16, so that both threads run.)
  for (std::size_t k = 0; k < 40; ++k) base.push_back(Vertex(static_cast<Mesh::size_type>(k * 67)));
  for (int backend : {1, 2, 3}) {
    std::vector<TS::Persistence_diagram> a(n), b(n);
    auto run = [&](auto tag, std::vector<TS::Persistence_diagram>& out) {
      auto np = TS::parameters::base_vertices(base);
      auto map = boost::make_iterator_property_map(out.begin(), vim);
      if (backend == 1)
        TS::compute_vertex_persistence_diagrams<decltype(tag)>(m, map, np.distance_backend(TS::Exact_geodesic_distance()));
      else if (backend == 2)
        TS::compute_vertex_persistence_diagrams<decltype(tag)>(m, map, np.distance_backend(TS::Heat_method_distance<>()));
      else
        TS::compute_vertex_persistence_diagrams<decltype(tag)>(
            m, map, np.distance_backend(TS::Heat_method_distance<CGAL::Heat_method_3::Direct>()));
    };
    run(CGAL::Sequential_tag(), a);
    run(CGAL::Parallel_if_available_tag(), b);
    BOOST_TEST((a == b));
  }
}

BOOST_AUTO_TEST_CASE(progress_callback_counts_and_stops)
{
  // The callback sees the count of base vertices done grow to the total, one
  // call at a time, and does not change the results; returning false stops the
  // run, which then writes only part of the map and returns false.
  Mesh m = read(data("elephant.off"));
  const std::size_t n = m.number_of_vertices();
  auto vim = get(boost::vertex_index, m);
  std::vector<std::vector<double> > plain(n);
  BOOST_TEST(TS::compute_vertex_signatures(m, boost::make_iterator_property_map(plain.begin(), vim)));
  for (int parallel = 0; parallel < 2; ++parallel) {
    std::vector<std::vector<double> > with_callback(n), stopped(n);
    std::atomic<int> inside(0);
    bool overlapped = false, increasing = true, right_total = true;
    std::size_t calls = 0, last = 0;
    auto count = [&](std::size_t done, std::size_t total) {
      if (inside.fetch_add(1) != 0) overlapped = true;
      increasing = increasing && done > last;
      right_total = right_total && total == n;
      last = done;
      ++calls;
      inside.fetch_sub(1);
      return true;
    };
    std::size_t calls_before_stop = 0;
    auto stop_early = [&](std::size_t, std::size_t) { return ++calls_before_stop < 3; };
    auto map = boost::make_iterator_property_map(with_callback.begin(), vim);
    auto stopped_map = boost::make_iterator_property_map(stopped.begin(), vim);
    bool completed, stop_completed;
    if (parallel) {
      completed = TS::compute_vertex_signatures<CGAL::Parallel_if_available_tag>(
          m, map, TS::parameters::progress_callback(count).number_of_threads(2));
      stop_completed = TS::compute_vertex_signatures<CGAL::Parallel_if_available_tag>(
          m, stopped_map, TS::parameters::progress_callback(stop_early).number_of_threads(2));
    } else {
      completed = TS::compute_vertex_signatures(m, map, TS::parameters::progress_callback(count));
      stop_completed = TS::compute_vertex_signatures(m, stopped_map, TS::parameters::progress_callback(stop_early));
    }
    BOOST_TEST(completed);
    BOOST_TEST((with_callback == plain));
    BOOST_TEST(!overlapped);
    BOOST_TEST(increasing);
    BOOST_TEST(right_total);
    BOOST_TEST(last == n);
    BOOST_TEST(calls > 10u); // after each group, not once at the end
    BOOST_TEST(!stop_completed);
    BOOST_TEST(calls_before_stop == 3u); // no call once it said stop
    std::size_t written = 0;
    for (std::size_t v = 0; v < n; ++v)
      if (!stopped[v].empty()) {
        ++written;
        BOOST_TEST((stopped[v] == plain[v]));
      }
    BOOST_TEST(written > 0u);
    BOOST_TEST(written < n / 2);
  }
}

BOOST_AUTO_TEST_CASE(query_object_equals_the_one_shot_functions)
{
  // Base_vertex_persistence reuses its backend from one query to the next: the
  // same results as the functions that build it at each call, for each backend,
  // in any order of queries, from a copy too; the distances given beside a
  // diagram are those of distances().
  const Mesh m = read(data("knot.off"));
  const std::size_t n = m.number_of_vertices();
  auto vim = get(boost::vertex_index, m);
  auto check = [&](const auto& np) {
    TS::Base_vertex_persistence<Mesh, std::decay_t<decltype(np)> > query(m, np);
    BOOST_TEST(query.number_of_vertices() == n);
    for (std::size_t k : {5u, 700u, 5u, 1999u}) {
      const Vertex x(static_cast<Mesh::size_type>(k));
      std::vector<double> expected(n), beside;
      TS::geodesic_distances(m, x, boost::make_iterator_property_map(expected.begin(), vim), np);
      const TS::Persistence_diagram diagram = TS::vertex_persistence_diagram(m, x, np);
      BOOST_TEST((query.distances(x) == expected));
      BOOST_TEST((query.diagram(x) == diagram));
      BOOST_TEST((query.diagram(x, beside) == diagram));
      BOOST_TEST((beside == expected));
      auto copy = query;
      BOOST_TEST((copy.diagram(x) == diagram));
    }
    BOOST_CHECK_THROW(query.diagram(Vertex(static_cast<Mesh::size_type>(n))), std::invalid_argument);
  };
  check(TS::parameters::default_values());
  check(TS::parameters::distance_backend(TS::Heat_method_distance<>()));
  check(TS::parameters::distance_backend(TS::Exact_geodesic_distance()));
}

BOOST_AUTO_TEST_CASE(backends_give_close_diagrams)
{
  Mesh m = read(hand);
  auto exact = TS::vertex_persistence_diagram(m, Vertex(10), TS::parameters::distance_backend(TS::Exact_geodesic_distance()));
  auto dijkstra = TS::vertex_persistence_diagram(m, Vertex(10));
  double e_exact = 0, e_dijkstra = 0;
  for (const auto& p : exact) if (p.is_essential()) e_exact = p.birth;
  for (const auto& p : dijkstra) if (p.is_essential()) e_dijkstra = p.birth;
  BOOST_TEST(e_dijkstra >= e_exact);
  BOOST_TEST(e_dijkstra <= 1.15 * e_exact);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(degenerate_input)

BOOST_AUTO_TEST_CASE(empty_mesh)
{
  Mesh m;
  auto sig = get(CGAL::dynamic_vertex_property_t<std::vector<double> >(), m);
  TS::compute_vertex_signatures(m, sig); // nothing to do, no error
  BOOST_CHECK_THROW(TS::vertex_persistence_diagram(m, Vertex(0)), std::invalid_argument);
}

BOOST_AUTO_TEST_CASE(isolated_vertices_and_several_components)
{
  Mesh m = read(data("tetrahedron.off"));
  Mesh second = read(data("tetrahedron.off"));
  for (Vertex v : second.vertices()) second.point(v) = second.point(v) + K::Vector_3(5, 0, 0);
  CGAL::copy_face_graph(second, m); // vertices 4..7
  const Vertex isolated = m.add_vertex(Point(9, 9, 9)); // vertex 8
  for (int backend : {0, 1}) {
    auto np = TS::parameters::vertex_index_map(get(boost::vertex_index, m));
    auto d = backend == 0 ? TS::vertex_persistence_diagram(m, Vertex(5), np)
                          : TS::vertex_persistence_diagram(m, Vertex(5), np.distance_backend(TS::Exact_geodesic_distance()));
    std::size_t essential = 0;
    for (const auto& p : d) {
      essential += p.is_essential();
      BOOST_TEST(p.peak >= 4u); // only the component of the base vertex
      BOOST_TEST(p.peak <= 7u);
    }
    BOOST_TEST(essential == 1u);
    auto alone = backend == 0 ? TS::vertex_persistence_diagram(m, isolated)
                              : TS::vertex_persistence_diagram(m, isolated, np.distance_backend(TS::Exact_geodesic_distance()));
    BOOST_REQUIRE_EQUAL(alone.size(), 1u);
    BOOST_TEST(alone[0].birth == 0.0);
    BOOST_TEST(alone[0].is_essential());
    auto dist = distances(m, Vertex(5), backend);
    BOOST_TEST(dist[0] == inf);
    BOOST_TEST(dist[8] == inf);
  }
  // The heat method needs every vertex on a face.
  BOOST_CHECK_THROW(distances(m, Vertex(5), 2), std::invalid_argument);
  m.remove_vertex(isolated);
  m.collect_garbage();
  auto heat = distances(m, Vertex(5), 2);
  BOOST_TEST(heat[0] == inf);
  BOOST_TEST(heat[5] == 0.0);
}

BOOST_AUTO_TEST_CASE(polygonal_faces)
{
  Mesh m = read(data("torus_quad.off"));
  BOOST_REQUIRE(!CGAL::is_triangle_mesh(m));
  BOOST_TEST(TS::vertex_persistence_diagram(m, Vertex(0)).size() >= 1u); // Dijkstra takes any polygon
  try {
    distances(m, Vertex(0), 1);
    BOOST_FAIL("the exact backend took quads");
  } catch (const std::invalid_argument& e) {
    BOOST_TEST(std::string(e.what()).find("triangle") != std::string::npos);
  }
  BOOST_CHECK_THROW(distances(m, Vertex(0), 2), std::invalid_argument);
}

BOOST_AUTO_TEST_CASE(zero_length_edges)
{
  // Two triangles sharing an edge, and a third whose two vertices coincide.
  Mesh m;
  Vertex a = m.add_vertex(Point(0, 0, 0)), b = m.add_vertex(Point(1, 0, 0)), c = m.add_vertex(Point(0, 1, 0)),
         d = m.add_vertex(Point(1, 1, 0)), e = m.add_vertex(Point(1, 1, 0));
  m.add_face(a, b, c);
  m.add_face(b, d, c);
  m.add_face(d, e, c);
  auto dj = distances(m, a, 0);
  BOOST_TEST(dj[d] == dj[e]);
  auto diagram = TS::vertex_persistence_diagram(m, a);
  for (const auto& p : diagram) BOOST_TEST((p.is_essential() || p.birth < p.death));
  try {
    distances(m, a, 1);
    BOOST_FAIL("the exact backend took a zero-area face");
  } catch (const std::invalid_argument& ex) {
    BOOST_TEST(std::string(ex.what()).find("zero area") != std::string::npos);
  }
  BOOST_CHECK_THROW(distances(m, a, 2), std::invalid_argument);
}

BOOST_AUTO_TEST_CASE(non_finite_coordinates_are_refused)
{
  for (double bad : {std::nan(""), inf, -inf}) {
    Mesh m = read(data("tetrahedron.off"));
    m.point(Vertex(2)) = Point(0, bad, 0);
    for (int backend : {0, 1, 2}) {
      try {
        distances(m, Vertex(0), backend);
        BOOST_FAIL("a non-finite coordinate was accepted");
      } catch (const std::invalid_argument& e) {
        BOOST_TEST(std::string(e.what()).find("vertex 2") != std::string::npos);
      }
    }
  }
}

Mesh scaled(Mesh m, double scale)
{
  for (Vertex v : m.vertices()) {
    const Point& p = m.point(v);
    m.point(v) = Point(scale * p.x(), scale * p.y(), scale * p.z());
  }
  return m;
}

// Distances scale with the mesh.  Dijkstra follows at every scale where the
// coordinates are accepted, its edges shorter than 1e-154 too (their squares
// underflow); the exact and heat backends, which raise lengths to the fourth
// power, refuse edges beyond [1e-60, 1e60] rather than answer 0 or DBL_MAX.
BOOST_AUTO_TEST_CASE(extreme_scales)
{
  // (Not the tetrahedron: by its symmetry the heat method's gradient is 0/0 on
  // the face opposite vertex 0, or rounding noise.)
  const Mesh unit = read(data("sphere.off"));
  const std::vector<double> reference[3] = {distances(unit, Vertex(0), 0), distances(unit, Vertex(0), 1),
                                            distances(unit, Vertex(0), 2)};
  for (double scale : {1e-200, 1e-170, 1e-50, 1e50, 1e80, 1e140}) {
    const Mesh m = scaled(unit, scale);
    for (int backend : {0, 1, 2}) {
      const bool refused = backend != 0 && (scale < 1e-60 || scale > 1e60);
      try {
        const std::vector<double> d = distances(m, Vertex(0), backend);
        BOOST_TEST(!refused, "backend " << backend << " took edges of length " << scale);
        for (std::size_t i = 0; i < d.size(); ++i)
          BOOST_TEST(d[i] / scale == reference[backend][i], boost::test_tools::tolerance(backend == 2 ? 1e-6 : 1e-9));
      } catch (const std::invalid_argument& e) {
        BOOST_TEST(refused, "backend " << backend << " at scale " << scale << ": " << e.what());
        BOOST_TEST(std::string(e.what()).find("edge lengths between 1e-60 and 1e60") != std::string::npos);
      }
    }
  }
  Mesh m = unit;
  m.point(Vertex(3)) = Point(0, 2e150, 0); // its squared lengths would overflow
  for (int backend : {0, 1, 2}) {
    try {
      distances(m, Vertex(0), backend);
      BOOST_FAIL("a coordinate of 2e150 was accepted");
    } catch (const std::invalid_argument& e) {
      BOOST_TEST(std::string(e.what()).find("vertex 3 has a coordinate too large") != std::string::npos);
    }
  }
}

// On the tetrahedron scaled by 1e10 (exactly: its coordinates are integers),
// vertices 1, 2, 3 get the same heat from vertex 0 and CGAL's heat method
// answers the largest double there: refused, not returned as a distance.
BOOST_AUTO_TEST_CASE(heat_method_without_a_solution_throws)
{
  const Mesh m = scaled(read(data("tetrahedron.off")), 1e10);
  try {
    distances(m, Vertex(0), 2);
    BOOST_FAIL("the heat method's NaN solution came back as distances");
  } catch (const std::runtime_error& e) {
    BOOST_TEST(std::string(e.what()).find("the heat method gave no distance") != std::string::npos);
  }
}

BOOST_AUTO_TEST_CASE(bad_edge_weights_and_bad_base_vertices)
{
  Mesh m = read(data("tetrahedron.off"));
  // 1e308: each weight is finite, but their sum is not, so path lengths could overflow.
  for (double w : {-1.0, std::nan(""), inf, 1e308}) {
    auto weights = boost::make_static_property_map<Mesh::Edge_index>(w);
    BOOST_CHECK_THROW(TS::vertex_persistence_diagram(m, Vertex(0), TS::parameters::edge_weight_map(weights)),
                      std::invalid_argument);
    // The exact backend measures the surface: it neither reads nor checks the weights.
    const auto exact = TS::parameters::distance_backend(TS::Exact_geodesic_distance());
    check_close(flat_points(TS::vertex_persistence_diagram(m, Vertex(0), exact.edge_weight_map(weights))),
                flat_points(TS::vertex_persistence_diagram(m, Vertex(0), exact)), 0);
  }
  BOOST_CHECK_THROW(TS::vertex_persistence_diagram(m, Vertex(4)), std::invalid_argument);
}

BOOST_AUTO_TEST_CASE(removed_vertices_and_bad_index_maps_are_refused)
{
  // A Surface_mesh with a removed vertex not yet collected: num_vertices()
  // counts it, vertices() skips it, so its index names no vertex.
  Mesh m = read(data("tetrahedron.off"));
  const Vertex lone = m.add_vertex(K::Point_3(5, 5, 5));
  m.remove_vertex(lone);
  auto refused = [](auto&& call) {
    try {
      call();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what()).find("collect_garbage") != std::string::npos;
    }
    return false;
  };
  BOOST_TEST(refused([&] { TS::vertex_persistence_diagram(m, Vertex(0)); }));
  BOOST_TEST(refused([&] {
    TS::vertex_persistence_diagram(m, Vertex(0), TS::parameters::distance_backend(TS::Boost_dijkstra_distance()));
  }));
  BOOST_TEST(refused([&] {
    TS::vertex_persistence_diagram(m, Vertex(0), TS::parameters::distance_backend(TS::Exact_geodesic_distance()));
  }));
  BOOST_TEST(refused([&] {
    TS::vertex_persistence_diagram(m, Vertex(0), TS::parameters::distance_backend(TS::Heat_method_distance<>()));
  }));
  m.collect_garbage();
  BOOST_TEST((TS::vertex_persistence_diagram(m, Vertex(0)) ==
              TS::vertex_persistence_diagram(read(data("tetrahedron.off")), Vertex(0))));

  // A user index map that gives two vertices one index, or an index out of range.
  const Mesh t = read(data("tetrahedron.off"));
  for (std::size_t bad : {0u, 9u}) {
    std::map<Vertex, std::size_t> index;
    for (Vertex v : t.vertices()) index[v] = v == Vertex(3) ? bad : std::size_t(v);
    BOOST_CHECK_THROW(TS::vertex_persistence_diagram(t, Vertex(0),
                                                     TS::parameters::vertex_index_map(boost::make_assoc_property_map(index))),
                      std::invalid_argument);
  }
}

BOOST_AUTO_TEST_CASE(signature_parameters_are_checked_before_the_distances)
{
  // Even with no base vertex to compute, a bad signature parameter is refused.
  const Mesh m = read(data("tetrahedron.off"));
  auto signatures = boost::make_vector_property_map<std::vector<double> >(get(boost::vertex_index, m));
  const std::vector<Vertex> none;
  BOOST_CHECK_THROW(TS::compute_vertex_signatures(m, signatures, TS::parameters::base_vertices(none).ball_radius(std::nan(""))),
                    std::invalid_argument);
  BOOST_CHECK_THROW(TS::compute_vertex_signatures(m, signatures, TS::parameters::base_vertices(none).signature_dimension(-1)),
                    std::invalid_argument);
  std::vector<double> out;
  BOOST_CHECK_THROW(TS::vertex_signature(m, Vertex(0), std::back_inserter(out), TS::parameters::ball_radius(-2.)),
                    std::invalid_argument);
}

BOOST_AUTO_TEST_CASE(heat_method_copies_outlive_the_original)
{
  // CGAL's copy of the heat method in its intrinsic Delaunay mode refers to the
  // original's intrinsic mesh: a copy must stay valid once the original is gone.
  const Mesh m = read(data("knot.off"));
  const auto np = TS::parameters::distance_backend(TS::Heat_method_distance<>());
  typedef TS::Base_vertex_persistence<Mesh, std::decay_t<decltype(np)> > Query;
  const TS::Persistence_diagram expected = TS::vertex_persistence_diagram(m, Vertex(7), np);
  std::unique_ptr<Query> original(new Query(m, np));
  std::unique_ptr<Query> copy(new Query(*original));
  original.reset();
  BOOST_TEST((copy->diagram(Vertex(7)) == expected));
  Query copy_of_copy(*copy);
  copy.reset();
  BOOST_TEST((copy_of_copy.diagram(Vertex(7)) == expected));
}

BOOST_AUTO_TEST_SUITE_END()
