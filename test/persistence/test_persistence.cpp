// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

// Superlevel persistence and the vector signature, on plain Boost.Graph graphs,
// against independent oracles: a brute force that recomputes the connected
// components of every superlevel set, closed-form cases, and SPEC's examples.

#define BOOST_TEST_MODULE persistence_and_vector
#include <boost/test/included/unit_test.hpp>

#include <CGAL/Topological_signatures_3/signature_vector.h>
#include <CGAL/Topological_signatures_3/superlevel_persistence.h>
#include <CGAL/Topological_signatures_3/internal/Superlevel_order_sorter.h>

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/connected_components.hpp>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <map>
#include <random>
#include <set>
#include <tuple>
#include <vector>

namespace TS = CGAL::Topological_signatures_3;
typedef boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS> Graph;
typedef std::tuple<double, double, std::size_t, std::size_t> Point_tuple;
const double inf = std::numeric_limits<double>::infinity();

std::vector<Point_tuple> as_sorted_tuples(const TS::Persistence_diagram& d)
{
  std::vector<Point_tuple> t;
  for (const auto& p : d) t.emplace_back(p.birth, p.death, p.saddle, p.peak);
  std::sort(t.begin(), t.end());
  return t;
}

TS::Persistence_diagram persistence(const Graph& g, const std::vector<double>& f)
{
  TS::Persistence_diagram d;
  TS::superlevel_persistence_diagram(g, boost::make_iterator_property_map(f.begin(), get(boost::vertex_index, g)),
                                     std::back_inserter(d));
  return d;
}

// The oracle: follow the filtration one vertex at a time in SPEC's total order
// and recompute the connected components of the whole prefix by a graph search
// each time.  A component is named by its peak (its first vertex in the order);
// when components meet, all but the one of earliest peak die at the new vertex.
TS::Persistence_diagram brute_force(const Graph& g, const std::vector<double>& f)
{
  const std::size_t n = f.size();
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < n; ++i)
    if (std::isfinite(f[i])) order.push_back(i);
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return f[a] > f[b] || (f[a] == f[b] && a < b); });
  std::vector<std::size_t> position(n, n);
  for (std::size_t r = 0; r < order.size(); ++r) position[order[r]] = r;

  auto peaks_of_prefix = [&](std::size_t k) { // component peak of each vertex in the first k
    std::vector<std::size_t> peak(n, n);
    for (std::size_t r = 0; r < k; ++r) {
      const std::size_t s = order[r];
      if (peak[s] != n) continue;
      std::vector<std::size_t> stack{s};
      peak[s] = s;
      while (!stack.empty()) {
        std::size_t v = stack.back();
        stack.pop_back();
        for (auto u : boost::make_iterator_range(adjacent_vertices(v, g)))
          if (position[u] < k && peak[u] == n) {
            peak[u] = s; // s is the earliest vertex of its component: its peak
            stack.push_back(u);
          }
      }
    }
    return peak;
  };

  TS::Persistence_diagram d;
  std::vector<std::size_t> before = peaks_of_prefix(0);
  for (std::size_t k = 1; k <= order.size(); ++k) {
    std::vector<std::size_t> after = peaks_of_prefix(k);
    const std::size_t v = order[k - 1];
    std::set<std::size_t> old_peaks;
    for (std::size_t r = 0; r + 1 < k; ++r) old_peaks.insert(before[order[r]]);
    for (std::size_t p : old_peaks)
      if (after[p] != p && f[v] != f[p]) {
        TS::Persistence_point point;
        point.birth = f[v];
        point.death = f[p];
        point.saddle = v;
        point.peak = p;
        d.push_back(point);
      }
    before = after;
  }
  std::set<std::size_t> final_peaks;
  for (std::size_t v : order) final_peaks.insert(before[v]);
  for (std::size_t p : final_peaks) {
    TS::Persistence_point point;
    point.birth = f[p];
    point.death = inf;
    point.peak = p;
    d.push_back(point);
  }
  return d;
}

Graph random_graph(std::mt19937& rng, std::size_t n, double edge_probability)
{
  Graph g(n);
  std::uniform_real_distribution<double> u(0, 1);
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t b = a + 1; b < n; ++b)
      if (u(rng) < edge_probability) add_edge(a, b, g);
  return g;
}

BOOST_AUTO_TEST_CASE(persistence_matches_brute_force_on_random_graphs)
{
  std::mt19937 rng(20261215);
  std::size_t cases = 0, points = 0, with_ties = 0;
  for (int trial = 0; trial < 1200; ++trial) {
    const std::size_t n = 1 + rng() % 40;
    const double p = std::uniform_real_distribution<double>(0.02, 0.3)(rng);
    Graph g = random_graph(rng, n, p);
    std::vector<double> f(n);
    const bool heavy_ties = trial % 2 == 0;
    for (auto& x : f)
      x = heavy_ties ? static_cast<double>(rng() % 4) : std::uniform_real_distribution<double>(-5, 5)(rng);
    if (trial % 7 == 0 && n > 2) f[rng() % n] = inf; // a vertex outside the filtration
    if (heavy_ties) ++with_ties;
    auto got = as_sorted_tuples(persistence(g, f));
    auto expected = as_sorted_tuples(brute_force(g, f));
    BOOST_REQUIRE_MESSAGE(got == expected, "trial " << trial << ": " << got.size() << " points, brute force "
                                                    << expected.size());
    ++cases;
    points += got.size();
  }
  BOOST_TEST(cases >= 1000u);
  BOOST_TEST(with_ties >= 500u);
  BOOST_TEST_MESSAGE(cases << " random graphs, " << points << " points, all equal to the brute force");
}

BOOST_AUTO_TEST_CASE(every_component_has_one_essential_point)
{
  std::mt19937 rng(7);
  for (int trial = 0; trial < 200; ++trial) {
    const std::size_t n = 1 + rng() % 30;
    Graph g = random_graph(rng, n, 0.05);
    std::vector<int> component(n);
    const std::size_t components = boost::connected_components(g, component.data());
    std::vector<double> f(n);
    for (auto& x : f) x = static_cast<double>(rng() % 5);
    std::size_t essential = 0;
    for (const auto& p : persistence(g, f)) {
      if (p.is_essential()) {
        ++essential;
        BOOST_TEST(p.saddle == TS::Persistence_point::no_vertex);
      } else {
        BOOST_TEST(p.birth < p.death); // zero persistence dropped, above the diagonal
        BOOST_TEST(component[p.saddle] == component[p.peak]);
      }
    }
    BOOST_TEST(essential == components);
  }
}

// A path seen from vertex c, f(i) = |i - c|: the two ends are peaks that meet at c.
BOOST_AUTO_TEST_CASE(path_closed_form)
{
  const std::size_t n = 11, c = 3;
  Graph g(n);
  for (std::size_t i = 0; i + 1 < n; ++i) add_edge(i, i + 1, g);
  std::vector<double> f(n);
  for (std::size_t i = 0; i < n; ++i) f[i] = std::abs(double(i) - double(c));
  auto d = as_sorted_tuples(persistence(g, f));
  std::vector<Point_tuple> expected = {Point_tuple(0., 3., c, 0), Point_tuple(7., inf, TS::Persistence_point::no_vertex, n - 1)};
  BOOST_TEST(d == expected);
}

// A star seen from its centre: arm k of length L_k gives (0, L_k), but the
// longest arm, which gives the essential point (L_max, +inf).
BOOST_AUTO_TEST_CASE(star_closed_form)
{
  const std::vector<std::size_t> lengths = {4, 9, 2, 9, 6, 1};
  Graph g(1);
  std::vector<double> f = {0};
  std::vector<std::size_t> tips;
  for (std::size_t L : lengths) {
    std::size_t previous = 0;
    for (std::size_t s = 1; s <= L; ++s) {
      std::size_t v = add_vertex(g);
      add_edge(previous, v, g);
      f.push_back(double(s));
      previous = v;
    }
    tips.push_back(previous);
  }
  auto d = persistence(g, f);
  std::multiset<std::pair<double, double>> got, expected;
  for (const auto& p : d) got.insert({p.birth, p.death});
  // Equal arms: the tie rule keeps the tip of smaller index alive.
  for (std::size_t k = 0; k < lengths.size(); ++k)
    expected.insert(k == 1 ? std::make_pair(9., inf) : std::make_pair(0., double(lengths[k])));
  BOOST_TEST((got == expected));
  for (const auto& p : d) {
    if (p.is_essential()) BOOST_TEST(p.peak == tips[1]);
    else BOOST_TEST(p.saddle == 0u);
  }
}

// A 4-connected grid with f the upper envelope of two L1 cones of heights h1 > h2
// and apices at L1 distance D: the two diamonds {f >= t} touch (two 4-adjacent
// cells) as soon as (h1 - t) + (h2 - t) >= D - 1, so the second cone gives the
// point (floor((h1 + h2 - D + 1) / 2), h2).
BOOST_AUTO_TEST_CASE(grid_closed_form)
{
  const int w = 40, h1 = 30, h2 = 21;
  const int a1x = 10, a1y = 12, a2x = 27, a2y = 20, D = (a2x - a1x) + (a2y - a1y);
  Graph g(w * w);
  std::vector<double> f(w * w);
  for (int x = 0; x < w; ++x)
    for (int y = 0; y < w; ++y) {
      const int i = x * w + y;
      if (x + 1 < w) add_edge(i, i + w, g);
      if (y + 1 < w) add_edge(i, i + 1, g);
      f[i] = std::max(h1 - std::abs(x - a1x) - std::abs(y - a1y), h2 - std::abs(x - a2x) - std::abs(y - a2y));
    }
  auto d = persistence(g, f);
  BOOST_REQUIRE(d.size() == 2u);
  const auto& finite = d[0].is_essential() ? d[1] : d[0];
  const auto& essential = d[0].is_essential() ? d[0] : d[1];
  BOOST_TEST(finite.birth == std::floor((h1 + h2 - D + 1) / 2.0));
  BOOST_TEST(finite.death == double(h2));
  BOOST_TEST(finite.peak == std::size_t(a2x * w + a2y));
  BOOST_TEST(essential.birth == double(h1));
  BOOST_TEST(essential.peak == std::size_t(a1x * w + a1y));
}

// The counting sort of the batched pipeline against a comparison sort with
// SPEC's order (decreasing value, ties by increasing index), on values that
// fill its buckets evenly, tie, crowd one bucket, span the doubles, or are not
// finite (left out).
BOOST_AUTO_TEST_CASE(counting_sort_equals_comparison_sort)
{
  std::mt19937 random(5);
  std::uniform_real_distribution<double> unit(0, 1);
  const double inf = std::numeric_limits<double>::infinity(), nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<std::vector<double> > cases = {{}, {2.5}, {inf, nan}, {0.0, -0.0, 0.0}, {1e308, -1e308, 0, 1e308},
                                             {3, 3, 3, 3, 3}};
  for (int c = 0; c < 6; ++c) {
    std::vector<double> v(2000);
    for (double& x : v) {
      if (c == 0) x = unit(random);                       // even
      if (c == 1) x = static_cast<double>(random() % 7);  // ties
      if (c == 2) x = unit(random) * 1e-6;                // crowded: see the outlier below
      if (c == 3) x = -50 + 100 * unit(random);           // negative
      if (c == 4) x = random() % 5 == 0 ? inf : unit(random); // unreachable vertices
      if (c == 5) x = std::ldexp(unit(random), static_cast<int>(random() % 2000) - 1000); // every scale
    }
    if (c == 2) v[17] = 1e12;
    cases.push_back(v);
  }
  CGAL::Topological_signatures_3::internal::Superlevel_order_sorter sorter;
  for (const std::vector<double>& values : cases) {
    std::vector<std::size_t> expected;
    for (std::size_t i = 0; i < values.size(); ++i)
      if (std::isfinite(values[i])) expected.push_back(i);
    std::sort(expected.begin(), expected.end(), [&](std::size_t a, std::size_t b) {
      return values[a] > values[b] || (values[a] == values[b] && a < b);
    });
    const auto& order = sorter(values.data(), values.size());
    BOOST_REQUIRE((std::vector<std::size_t>(order.begin(), order.end()) == expected));
    for (std::size_t r = 0; r < order.size(); ++r) BOOST_REQUIRE(sorter.sorted_values()[r] == values[order[r]]);
  }
}

BOOST_AUTO_TEST_CASE(nan_values_are_refused)
{
  Graph g(3);
  add_edge(0, 1, g);
  std::vector<double> f = {1, std::nan(""), 0};
  BOOST_CHECK_THROW(persistence(g, f), std::invalid_argument);
}

BOOST_AUTO_TEST_CASE(empty_and_edgeless_graphs)
{
  Graph empty;
  BOOST_TEST(persistence(empty, {}).empty());
  Graph isolated(3);
  auto d = persistence(isolated, {2, 1, 2});
  BOOST_TEST(d.size() == 3u);
  for (const auto& p : d) BOOST_TEST(p.is_essential());
}

// ---------------------------------------------------------------- vector

typedef std::vector<std::pair<double, double> > Raw_diagram;

Raw_diagram as_raw(const TS::Persistence_diagram& d)
{
  Raw_diagram raw;
  for (const auto& p : d) raw.emplace_back(p.birth, p.death);
  return raw;
}

std::vector<double> vec(const Raw_diagram& d, std::size_t D, bool use_log = false, bool ecc = false,
                        double radius = inf)
{
  std::vector<double> v;
  TS::signature_vector(d, std::back_inserter(v),
                       TS::parameters::signature_dimension(D).use_log_scaling(use_log).add_eccentricity_term(ecc)
                           .ball_radius(radius));
  return v;
}

BOOST_AUTO_TEST_CASE(spec_worked_examples)
{
  typedef std::vector<double> V;
  BOOST_TEST(vec({{0, 4}, {1, 2}, {3, 8}}, 6) == V({2, 0.5, 0.5, 0, 0, 0}), boost::test_tools::per_element());
  BOOST_TEST(vec({{3, 8}, {1, 2}, {0, 4}}, 6) == V({2, 0.5, 0.5, 0, 0, 0}), boost::test_tools::per_element());
  BOOST_TEST(vec({{0, 1}, {0, 10}}, 6) == V({0.5, 0, 0, 0, 0, 0}), boost::test_tools::per_element());
  BOOST_TEST(vec({{0, 4}, {1, 2}, {3, inf}}, 6) == V({2, 0.5, 0.5, 0, 0, 0}), boost::test_tools::per_element());
  BOOST_TEST(vec({{0, 6}, {1, 3}, {2, 9}, {0.5, 1}}, 6) == V({3, 1, 1, 0.25, 0.25, 0.25}),
             boost::test_tools::per_element());
}

BOOST_AUTO_TEST_CASE(scaling_truncation_and_eccentricity_term)
{
  // log(1 + t) on each coordinate: (0, e - 1) becomes (0, 1), d = 0.5.
  const double e1 = std::exp(1.0) - 1;
  auto v = vec({{0, e1}, {2, inf}}, 3, true);
  BOOST_TEST(v[0] == 0.5, boost::test_tools::tolerance(1e-15));
  BOOST_TEST(v[1] == 0.0);
  auto w = vec({{0, e1}, {2, inf}}, 3, true, true);
  BOOST_TEST(w.size() == 3u);
  BOOST_TEST(w[0] == std::log1p(2.0), boost::test_tools::tolerance(1e-15));
  BOOST_TEST(w[1] == 0.5, boost::test_tools::tolerance(1e-15));
  BOOST_TEST(vec({{0, 4}, {1, 2}, {3, 8}}, 1) == std::vector<double>({2}), boost::test_tools::per_element());
  BOOST_TEST(vec({}, 4) == std::vector<double>(4, 0.), boost::test_tools::per_element());
  BOOST_TEST(vec({{0, 4}}, 0).empty());
}

BOOST_AUTO_TEST_CASE(vector_rejects_bad_points)
{
  BOOST_CHECK_THROW(vec({{0, std::nan("")}}, 3), std::invalid_argument);
  BOOST_CHECK_THROW(vec({{2, 1}}, 3), std::invalid_argument);
  BOOST_CHECK_THROW(vec({{inf, inf}}, 3), std::invalid_argument);
  BOOST_CHECK_THROW(vec({{-2, 1}}, 3, true), std::invalid_argument);
  // A birth of -infinity, of either kind of point, is infinite too (without the
  // log scaling, which would refuse it anyway).
  BOOST_CHECK_THROW(vec({{-inf, 1}}, 3, false), std::invalid_argument);
  BOOST_CHECK_THROW(vec({{-inf, -inf}}, 3, false), std::invalid_argument);
  BOOST_CHECK_THROW(vec({{-inf, inf}}, 3, false, true), std::invalid_argument);
  // The distance to the diagonal of a point whose death - birth overflows a
  // double, though its half does not (its pair term with the essential point).
  BOOST_TEST(vec({{-1e308, 1e308}, {0, inf}}, 1, false) == std::vector<double>({1e308}),
             boost::test_tools::per_element());
}

// Every pair, sorted: the definition itself, against the pruned selection.
std::vector<double> all_pairs(const Raw_diagram& d, std::size_t D)
{
  auto to_diagonal = [](const std::pair<double, double>& p) { return p.second == inf ? inf : (p.second - p.first) / 2; };
  std::vector<double> terms;
  for (std::size_t i = 0; i < d.size(); ++i)
    for (std::size_t j = i + 1; j < d.size(); ++j) {
      const auto &p = d[i], &q = d[j];
      double dist;
      if (p.second == inf && q.second == inf) dist = std::abs(p.first - q.first);
      else if (p.second == inf || q.second == inf) dist = inf;
      else dist = std::max(std::abs(p.first - q.first), std::abs(p.second - q.second));
      terms.push_back(std::min({dist, to_diagonal(p), to_diagonal(q)}));
    }
  std::sort(terms.rbegin(), terms.rend());
  terms.resize(D, 0.);
  return terms;
}

Raw_diagram random_diagram(std::mt19937& rng, bool on_grid)
{
  Raw_diagram d;
  const std::size_t n = rng() % 25;
  for (std::size_t k = 0; k < n; ++k) {
    double b, l;
    if (on_grid) {
      b = double(rng() % 5);
      l = double(rng() % 4);
    } else {
      b = std::uniform_real_distribution<double>(0, 10)(rng);
      l = std::uniform_real_distribution<double>(0, 5)(rng);
    }
    d.emplace_back(b, b + l);
  }
  for (unsigned e = rng() % 3; e > 0; --e) d.emplace_back(double(rng() % 10), inf);
  return d;
}

BOOST_AUTO_TEST_CASE(vector_equals_all_pairs_and_ignores_order)
{
  std::mt19937 rng(42);
  for (int trial = 0; trial < 3000; ++trial) {
    Raw_diagram d = random_diagram(rng, trial % 3 == 0);
    const std::size_t D = 1 + rng() % 30;
    const auto v = vec(d, D);
    BOOST_REQUIRE(v == all_pairs(d, D));
    std::shuffle(d.begin(), d.end(), rng);
    BOOST_REQUIRE(vec(d, D) == v); // bit for bit
    BOOST_REQUIRE(std::is_sorted(v.rbegin(), v.rend()));
  }
}

BOOST_AUTO_TEST_CASE(vector_of_persistence_points_equals_vector_of_pairs)
{
  std::mt19937 rng(3);
  Graph g = random_graph(rng, 60, 0.06);
  std::vector<double> f(60);
  for (auto& x : f) x = std::uniform_real_distribution<double>(0, 3)(rng);
  auto d = persistence(g, f);
  std::vector<double> a, b;
  TS::signature_vector(d, std::back_inserter(a));
  TS::signature_vector(as_raw(d), std::back_inserter(b));
  BOOST_TEST(a == b, boost::test_tools::per_element());
  BOOST_TEST(a.size() == TS::default_signature_dimension);
}

// A ball radius R gives the vector of min(f, R): checked against the diagram of
// the clipped function itself, whose plateau at R is full of ties (SPEC's tie
// rule decides which component of the plateau is the eldest, not the points).
BOOST_AUTO_TEST_CASE(ball_radius_is_the_vector_of_the_clipped_function)
{
  std::mt19937 rng(20261217);
  std::size_t compared = 0, truncated = 0;
  for (int trial = 0; trial < 1500; ++trial) {
    const std::size_t n = 1 + rng() % 40;
    Graph g = random_graph(rng, n, std::uniform_real_distribution<double>(0.02, 0.3)(rng));
    std::vector<double> f(n);
    const bool heavy_ties = trial % 2 == 0;
    for (auto& x : f)
      x = heavy_ties ? static_cast<double>(rng() % 6) : std::uniform_real_distribution<double>(0, 5)(rng);
    // A radius on a value (ties with it), between values, below or above them all.
    double radius;
    switch (trial % 4) {
      case 0: radius = f[rng() % n]; break;
      case 1: radius = std::uniform_real_distribution<double>(0, 5)(rng); break;
      case 2: radius = trial % 8 == 2 ? -0.5 : 0.; break;
      default: radius = trial % 8 == 3 ? 6. : inf;
    }
    std::vector<double> clipped(f);
    for (auto& x : clipped) x = std::min(x, radius);
    const Raw_diagram whole = as_raw(persistence(g, f)), of_clipped = as_raw(persistence(g, clipped));
    const std::size_t D = 1 + rng() % 20;
    for (int ecc = 0; ecc < 2; ++ecc)
      for (int use_log = 0; use_log < 2; ++use_log) {
        const auto expected = vec(of_clipped, D, use_log != 0, ecc != 0);
        BOOST_REQUIRE_MESSAGE(vec(whole, D, use_log != 0, ecc != 0, radius) == expected,
                              "trial " << trial << ", radius " << radius); // bit for bit
        ++compared;
      }
    truncated += vec(whole, D, false, true, radius) != vec(whole, D, false, true);
  }
  BOOST_TEST(truncated >= 500u); // the radius changes the vector in most trials
  BOOST_TEST_MESSAGE(compared << " vectors with a ball radius equal to those of the clipped function");
}

BOOST_AUTO_TEST_CASE(ball_radius_closed_form_and_errors)
{
  typedef std::vector<double> V;
  // R = 3: (0, 4) -> (0, 3), (1, 2) kept, (3, 8) left out (its saddle is at R),
  // the essential point (5, inf) -> (3, inf).
  BOOST_TEST(vec({{0, 4}, {1, 2}, {3, 8}}, 6, false, false, 3) == V({0.5, 0, 0, 0, 0, 0}),
             boost::test_tools::per_element());
  BOOST_TEST(vec({{0, 4}, {1, 2}, {3, 8}, {5, inf}}, 6, false, true, 3) == V({3, 1.5, 0.5, 0.5, 0, 0}),
             boost::test_tools::per_element());
  BOOST_TEST(vec({{0, 4}, {1, 2}, {3, 8}, {5, inf}}, 6, false, true, 100) ==
                 vec({{0, 4}, {1, 2}, {3, 8}, {5, inf}}, 6, false, true),
             boost::test_tools::per_element());
  BOOST_CHECK_THROW(vec({{0, 4}}, 3, false, false, std::nan("")), std::invalid_argument);
  BOOST_CHECK_THROW(vec({{0, 4}}, 3, true, false, -1), std::invalid_argument);
  BOOST_CHECK_THROW(vec({{0, 4}}, 3, false, false, -inf), std::invalid_argument);
  BOOST_TEST(vec({{0, 4}, {2, inf}}, 3, false, true, -1) == V({-1, 0, 0}), boost::test_tools::per_element());
}
