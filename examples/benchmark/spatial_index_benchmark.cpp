// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

// The package's kd-tree (internal/Kd_tree.h) against CGAL's Kd_tree of
// Spatial_searching on the two queries the package makes of it, in the same
// run, with the ratio CGAL / ours:
// - Euclidean balls around every vertex of a mesh scaled to unit area, among a
//   stride sample of the vertices, as the classical face features ask;
// - the 100 nearest of 20,000 clustered points in dimension 11 and 30, in the
//   Euclidean and the Chebyshev metric, as the nearest-neighbour labeling asks;
//   both answers are checked against a brute-force search on 200 queries.
// The third use, the layered l-infinity queries of the bottleneck distance,
// has no counterpart in CGAL.
//
// Usage: spatial_index_benchmark [MESH (default: the hand the examples carry)]

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/Polygon_mesh_processing/measure.h>

#include <CGAL/Epick_d.h>
#include <CGAL/Euclidean_distance.h>
#include <CGAL/Fuzzy_sphere.h>
#include <CGAL/Kd_tree.h>
#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Search_traits_3.h>
#include <CGAL/Search_traits_adapter.h>
#include <CGAL/Search_traits_d.h>
#include <CGAL/Weighted_Minkowski_distance.h>
#include <CGAL/property_map.h>

#include <CGAL/Topological_signatures_3/internal/Kd_tree.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <numeric>
#include <random>
#include <vector>

typedef CGAL::Simple_cartesian<double> K;
typedef K::Point_3 Point;
namespace TSI = CGAL::Topological_signatures_3::internal;

static double now()
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// ----------------------------------------------------------------- balls

static void balls(const std::vector<Point>& points)
{
  typedef CGAL::Search_traits_3<K> Base;
  typedef CGAL::Pointer_property_map<Point>::type Map;
  typedef CGAL::Search_traits_adapter<std::size_t, Map, Base> Traits;
  typedef CGAL::Kd_tree<Traits> Tree;
  typedef CGAL::Fuzzy_sphere<Traits> Sphere;
  std::vector<Point> copy(points); // Pointer_property_map wants a mutable range
  const Map map = CGAL::make_property_map(copy);
  const std::size_t n = points.size();
  std::printf("balls around %zu vertices      ours (s)   CGAL (s)   CGAL/ours\n", n);
  for (double radius : {0.02, 0.05, 0.1, 0.2}) {
    // The sampling of the classical features: about 200 points in a ball.
    const std::size_t stride = (std::max<std::size_t>)(1, std::size_t(double(n) * CGAL_PI * radius * radius / 200));
    std::vector<std::size_t> sample;
    for (std::size_t i = 0; i < n; i += stride) sample.push_back(i);
    std::size_t ours_total = 0, cgal_total = 0;
    std::vector<std::size_t> ids;
    const double t0 = now();
    TSI::Kd_tree<3> ours;
    ours.build(sample.size(), 3, 8, [&](std::size_t i, std::size_t a) { return points[sample[i]][int(a)]; });
    for (std::size_t v = 0; v < n; ++v) {
      const double q[3] = {points[v].x(), points[v].y(), points[v].z()};
      ours.ball(q, radius, ids);
      ours_total += ids.size();
    }
    const double t1 = now();
    Tree cgal(sample.begin(), sample.end(), Tree::Splitter(), Traits(map));
    cgal.build();
    for (std::size_t v = 0; v < n; ++v) {
      ids.clear();
      cgal.search(std::back_inserter(ids), Sphere(points[v], radius, 0., Traits(map)));
      cgal_total += ids.size();
    }
    const double t2 = now();
    std::printf("  radius %-5g (%5zu indexed)  %8.4f   %8.4f   %6.2f%s\n", radius, sample.size(), t1 - t0, t2 - t1,
                (t2 - t1) / (t1 - t0), ours_total == cgal_total ? "" : "   (the two disagree)");
  }
}

// ----------------------------------------------------------- neighbours

typedef CGAL::Epick_d<CGAL::Dynamic_dimension_tag> Kd;
typedef Kd::Point_d Point_d;
typedef CGAL::Search_traits_d<Kd> Base_d;
typedef CGAL::Pointer_property_map<Point_d>::type Map_d;
typedef CGAL::Search_traits_adapter<std::size_t, Map_d, Base_d> Traits_d;

template <typename Metric>
static std::vector<std::size_t> brute_force(const std::vector<double>& rows, std::size_t d, const double* q,
                                            std::size_t k)
{
  std::vector<std::pair<double, std::size_t> > all;
  for (std::size_t i = 0; i * d < rows.size(); ++i) {
    double s = 0;
    for (std::size_t a = 0; a < d; ++a) s = Metric::add(s, rows[i * d + a] - q[a]);
    all.emplace_back(s, i);
  }
  std::partial_sort(all.begin(), all.begin() + k, all.end());
  std::vector<std::size_t> ids;
  for (std::size_t i = 0; i < k; ++i) ids.push_back(all[i].second);
  std::sort(ids.begin(), ids.end());
  return ids;
}

template <typename Metric, typename Cgal_distance>
static void neighbours(const char* name, const std::vector<double>& rows, const std::vector<double>& queries,
                       std::size_t d, std::size_t k, const Cgal_distance& cgal_distance)
{
  typedef CGAL::Distance_adapter<std::size_t, Map_d, Cgal_distance> Distance;
  typedef CGAL::Orthogonal_k_neighbor_search<Traits_d, Distance> Search;
  const std::size_t n = rows.size() / d, q_count = queries.size() / d, checked = 200;
  std::vector<Point_d> points;
  for (std::size_t i = 0; i < n; ++i) points.emplace_back(int(d), rows.begin() + i * d, rows.begin() + (i + 1) * d);
  const Map_d map = CGAL::make_property_map(points);
  std::vector<std::vector<std::size_t> > ours_answer(checked), cgal_answer(checked);

  const double t0 = now();
  TSI::Kd_tree<> ours;
  ours.build(n, d, 64, [&](std::size_t i, std::size_t a) { return rows[i * d + a]; });
  std::vector<std::size_t> ids;
  for (std::size_t q = 0; q < q_count; ++q) {
    ours.nearest<Metric>(&queries[q * d], k, ids);
    if (q < checked) ours_answer[q] = ids;
  }
  const double t1 = now();
  std::vector<std::size_t> all(n);
  std::iota(all.begin(), all.end(), std::size_t(0));
  typename Search::Tree cgal(all.begin(), all.end(), typename Search::Tree::Splitter(), Traits_d(map));
  cgal.build();
  for (std::size_t q = 0; q < q_count; ++q) {
    const Point_d query(int(d), queries.begin() + q * d, queries.begin() + (q + 1) * d);
    Search search(cgal, query, unsigned(k), 0, true, Distance(map, cgal_distance));
    if (q < checked)
      for (auto it = search.begin(); it != search.end(); ++it) cgal_answer[q].push_back(it->first);
  }
  const double t2 = now();

  std::size_t ours_wrong = 0, cgal_wrong = 0;
  for (std::size_t q = 0; q < checked; ++q) {
    const std::vector<std::size_t> expected = brute_force<Metric>(rows, d, &queries[q * d], k);
    std::sort(ours_answer[q].begin(), ours_answer[q].end());
    std::sort(cgal_answer[q].begin(), cgal_answer[q].end());
    ours_wrong += ours_answer[q] != expected;
    cgal_wrong += cgal_answer[q] != expected;
  }
  std::printf("  d = %-2zu %-10s %8.4f   %8.4f   %6.2f   %zu / %zu        %zu / %zu\n", d, name, t1 - t0, t2 - t1,
              (t2 - t1) / (t1 - t0), ours_wrong, checked, cgal_wrong, checked);
}

int main(int argc, char** argv)
{
  const char* path = argc > 1 ? argv[1] : TOPOSIG_EXAMPLE_MESH;
  CGAL::Surface_mesh<Point> mesh;
  if (!CGAL::IO::read_polygon_mesh(path, mesh) || num_vertices(mesh) == 0) {
    std::fprintf(stderr, "spatial_index_benchmark: cannot read a mesh from %s\n", path);
    return 2;
  }
  const double scale = 1 / std::sqrt(CGAL::Polygon_mesh_processing::area(mesh));
  std::vector<Point> points;
  for (auto v : vertices(mesh)) {
    const Point& p = mesh.point(v);
    points.emplace_back(p.x() * scale, p.y() * scale, p.z() * scale);
  }
  balls(points);

  std::printf("100 nearest of 20000, 5000 queries  ours (s)   CGAL (s)   CGAL/ours   ours wrong   CGAL wrong\n");
  std::mt19937_64 rng(7);
  std::normal_distribution<double> normal(0, 1);
  for (std::size_t d : {11, 30}) {
    // Clustered, as signatures are: 20 centres, unit spread around each.
    std::vector<std::vector<double> > centres(20, std::vector<double>(d));
    for (auto& c : centres)
      for (double& x : c) x = 3 * normal(rng);
    auto draw = [&](std::size_t count) {
      std::vector<double> rows;
      for (std::size_t i = 0; i < count; ++i) {
        const std::vector<double>& c = centres[rng() % centres.size()];
        for (std::size_t a = 0; a < d; ++a) rows.push_back(c[a] + normal(rng));
      }
      return rows;
    };
    const std::vector<double> rows = draw(20000), queries = draw(5000);
    neighbours<TSI::Squared_euclidean_metric>("euclidean", rows, queries, d, 100, CGAL::Euclidean_distance<Base_d>());
    const std::vector<double> unit(d, 1.);
    // Power 0: the l-infinity metric (weights 1).
    neighbours<TSI::Chebyshev_metric>("chebyshev", rows, queries, d, 100,
                                      CGAL::Weighted_Minkowski_distance<Base_d>(0, int(d), unit.begin(), unit.end()));
  }
  return 0;
}
