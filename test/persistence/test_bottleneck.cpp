// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

// The exact bottleneck distance, against independent oracles: on small
// diagrams, every candidate value in increasing order with a perfect-matching
// test by exhaustive search; on larger ones, all candidates sorted with a plain
// augmenting-path matching on the listed graph.  Then the metric axioms, the
// returned matchings, the error paths, and the stability of the vector
// signature (Theorem 3.2).  Compiled into test_persistence, which defines the
// Boost.Test module.

#include <boost/test/unit_test.hpp>

#include <CGAL/Topological_signatures_3/bottleneck_distance.h>
#include <CGAL/Topological_signatures_3/signature_vector.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <iterator>
#include <limits>
#include <random>
#include <utility>
#include <vector>

namespace {

namespace TS = CGAL::Topological_signatures_3;
typedef std::vector<std::pair<double, double> > Diagram;
const double inf = std::numeric_limits<double>::infinity();
const std::size_t no_point = TS::Bottleneck_matching::no_point;

double cost(const std::pair<double, double>& p, const std::pair<double, double>& q)
{
  return std::max(std::abs(p.first - q.first), std::abs(p.second - q.second));
}
double to_diagonal(const std::pair<double, double>& p) { return (p.second - p.first) / 2; }

void split(const Diagram& d, Diagram& finite, std::vector<double>& essential)
{
  for (const auto& p : d) {
    if (p.second == inf) essential.push_back(p.first);
    else finite.push_back(p);
  }
}

// Essential points: the best of all bijections, by permutations.
double brute_essential_cost(std::vector<double> a, const std::vector<double>& b)
{
  if (a.size() != b.size()) return inf;
  std::sort(a.begin(), a.end());
  double best = inf;
  do {
    double worst = 0;
    for (std::size_t k = 0; k < a.size(); ++k) worst = std::max(worst, std::abs(a[k] - b[k]));
    best = std::min(best, worst);
  } while (std::next_permutation(a.begin(), a.end()));
  return best;
}

// Is there a way to match every point of A to a point of B or to the diagonal,
// each point of B used once and the rest of B sent to the diagonal, with every
// cost <= e?  Exhaustive search over the points of A, memoized on the set of
// points of B already used.
struct Cover_search
{
  const Diagram &a, &b;
  double e;
  std::vector<signed char> memo;

  Cover_search(const Diagram& a_, const Diagram& b_, double e_)
    : a(a_), b(b_), e(e_), memo((a_.size() + 1) << b_.size(), -1) {}

  bool run(std::size_t i, unsigned used)
  {
    signed char& m = memo[(i << b.size()) | used];
    if (m >= 0) return m != 0;
    bool ok = false;
    if (i == a.size()) {
      ok = true;
      for (std::size_t j = 0; j < b.size(); ++j)
        if (!(used >> j & 1u) && to_diagonal(b[j]) > e) ok = false;
    } else {
      ok = to_diagonal(a[i]) <= e && run(i + 1, used);
      for (std::size_t j = 0; j < b.size() && !ok; ++j)
        if (!(used >> j & 1u) && cost(a[i], b[j]) <= e) ok = run(i + 1, used | (1u << j));
    }
    m = ok ? 1 : 0;
    return ok;
  }
};

// The same question asked literally on the reduced bipartite graph (points of
// A and diagonal copies of B against points of B and diagonal copies of A):
// a perfect matching by exhaustive search over subsets of the right side.
bool reduced_graph_has_perfect_matching(const Diagram& a, const Diagram& b, double e)
{
  const std::size_t na = a.size(), nb = b.size(), n = na + nb;
  std::vector<std::vector<bool> > edge(n, std::vector<bool>(n, false));
  for (std::size_t i = 0; i < na; ++i) {
    for (std::size_t j = 0; j < nb; ++j) edge[i][j] = cost(a[i], b[j]) <= e;
    edge[i][nb + i] = to_diagonal(a[i]) <= e;
  }
  for (std::size_t j = 0; j < nb; ++j) {
    edge[na + j][j] = to_diagonal(b[j]) <= e;
    for (std::size_t i = 0; i < na; ++i) edge[na + j][nb + i] = true;
  }
  // reachable[mask]: the first popcount(mask) left vertices can use exactly the right vertices of mask.
  std::vector<bool> reachable(std::size_t(1) << n, false);
  reachable[0] = true;
  for (std::size_t mask = 0; mask < reachable.size(); ++mask) {
    if (!reachable[mask]) continue;
    std::size_t l = 0;
    for (std::size_t t = mask; t; t &= t - 1) ++l;
    if (l == n) return true;
    for (std::size_t r = 0; r < n; ++r)
      if (!(mask >> r & 1u) && edge[l][r]) reachable[mask | (std::size_t(1) << r)] = true;
  }
  return n == 0;
}

// The brute force: the least candidate value at which a perfect matching exists.
double brute_force(const Diagram& a, const Diagram& b, bool literal_check)
{
  Diagram fa, fb;
  std::vector<double> ea, eb;
  split(a, fa, ea);
  split(b, fb, eb);
  const double essential = brute_essential_cost(ea, eb);
  if (essential == inf) return inf;
  std::vector<double> candidates;
  for (const auto& p : fa) candidates.push_back(to_diagonal(p));
  for (const auto& q : fb) candidates.push_back(to_diagonal(q));
  for (const auto& p : fa)
    for (const auto& q : fb) candidates.push_back(cost(p, q));
  std::sort(candidates.begin(), candidates.end());
  double finite = 0;
  for (double e : candidates) {
    Cover_search search(fa, fb, e);
    const bool ok = search.run(0, 0);
    if (literal_check) BOOST_REQUIRE(ok == reduced_graph_has_perfect_matching(fa, fb, e));
    if (ok) {
      finite = e;
      break;
    }
  }
  return std::max(essential, finite);
}

// A second oracle for larger diagrams: every candidate sorted, a binary search
// with Kuhn's augmenting paths on the listed reduced graph (diagonal copies
// included as vertices).
double reference_distance(const Diagram& a, const Diagram& b)
{
  Diagram fa, fb;
  std::vector<double> ea, eb;
  split(a, fa, ea);
  split(b, fb, eb);
  if (ea.size() != eb.size()) return inf;
  std::sort(ea.begin(), ea.end());
  std::sort(eb.begin(), eb.end());
  double essential = 0;
  for (std::size_t k = 0; k < ea.size(); ++k) essential = std::max(essential, std::abs(ea[k] - eb[k]));
  const std::size_t na = fa.size(), nb = fb.size(), n = na + nb;
  std::vector<double> candidates;
  for (const auto& p : fa) candidates.push_back(to_diagonal(p));
  for (const auto& q : fb) candidates.push_back(to_diagonal(q));
  for (const auto& p : fa)
    for (const auto& q : fb) candidates.push_back(cost(p, q));
  if (candidates.empty()) return essential;
  std::sort(candidates.begin(), candidates.end());
  candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
  auto perfect = [&](double e) {
    std::vector<std::vector<std::size_t> > adjacency(n);
    for (std::size_t i = 0; i < na; ++i) {
      for (std::size_t j = 0; j < nb; ++j)
        if (cost(fa[i], fb[j]) <= e) adjacency[i].push_back(j);
      if (to_diagonal(fa[i]) <= e) adjacency[i].push_back(nb + i);
    }
    for (std::size_t j = 0; j < nb; ++j) {
      if (to_diagonal(fb[j]) <= e) adjacency[na + j].push_back(j);
      for (std::size_t i = 0; i < na; ++i) adjacency[na + j].push_back(nb + i);
    }
    std::vector<std::size_t> mate(n, no_point);
    std::vector<std::size_t> seen(n, no_point);
    std::function<bool(std::size_t, std::size_t)> try_left = [&](std::size_t l, std::size_t round) {
      for (std::size_t r : adjacency[l]) {
        if (seen[r] == round) continue;
        seen[r] = round;
        if (mate[r] == no_point || try_left(mate[r], round)) {
          mate[r] = l;
          return true;
        }
      }
      return false;
    };
    for (std::size_t l = 0; l < n; ++l)
      if (!try_left(l, l)) return false;
    return true;
  };
  std::size_t first = 0, last = candidates.size() - 1; // the largest candidate is always feasible
  while (first < last) {
    const std::size_t mid = (first + last) / 2;
    if (perfect(candidates[mid])) last = mid;
    else first = mid + 1;
  }
  return std::max(essential, candidates[first]);
}

Diagram random_diagram(std::mt19937_64& rng, std::size_t n, bool on_grid)
{
  std::uniform_real_distribution<double> unit(0, 1);
  std::exponential_distribution<double> persistence(3.0);
  std::uniform_int_distribution<int> small(0, 4);
  Diagram d;
  for (std::size_t k = 0; k < n; ++k) {
    if (on_grid) {
      const double b = small(rng);
      d.emplace_back(b, b + small(rng));
    } else {
      const double b = unit(rng);
      d.emplace_back(b, b + (unit(rng) < 0.5 ? persistence(rng) : unit(rng)));
    }
  }
  return d;
}

void add_essential_points(std::mt19937_64& rng, Diagram& d, std::size_t k, bool on_grid)
{
  std::uniform_real_distribution<double> unit(0, 2);
  std::uniform_int_distribution<int> small(0, 4);
  for (std::size_t t = 0; t < k; ++t) d.emplace_back(on_grid ? double(small(rng)) : unit(rng), inf);
}

// A random pair of diagrams for the comparisons: sizes 0..max_size, a third on
// an integer grid (ties, equal points, points on the diagonal), some with
// essential points, B sometimes a copy of A with a few points moved.
std::pair<Diagram, Diagram> random_pair(std::mt19937_64& rng, std::size_t max_size, std::size_t round)
{
  std::uniform_int_distribution<std::size_t> size(0, max_size);
  std::uniform_real_distribution<double> unit(0, 1);
  const bool on_grid = round % 3 == 0;
  Diagram a = random_diagram(rng, size(rng), on_grid);
  Diagram b;
  if (!a.empty() && unit(rng) < 0.25) {
    b = a;
    std::shuffle(b.begin(), b.end(), rng);
    b.resize(std::uniform_int_distribution<std::size_t>(0, b.size())(rng));
    for (auto& p : b)
      if (unit(rng) < 0.3) p.second += on_grid ? 1 : 0.05 * unit(rng);
    Diagram extra = random_diagram(rng, std::uniform_int_distribution<std::size_t>(0, 2)(rng), on_grid);
    b.insert(b.end(), extra.begin(), extra.end());
    if (b.size() > max_size) b.resize(max_size);
  } else {
    b = random_diagram(rng, size(rng), on_grid);
  }
  if (round % 4 == 1) {
    std::uniform_int_distribution<std::size_t> count(0, 2);
    const std::size_t ka = count(rng);
    add_essential_points(rng, a, ka, on_grid);
    add_essential_points(rng, b, unit(rng) < 0.75 ? ka : count(rng), on_grid);
  }
  std::shuffle(a.begin(), a.end(), rng);
  std::shuffle(b.begin(), b.end(), rng);
  return {a, b};
}

// The returned matching uses every point once and its largest cost is the distance.
void check_matching(const Diagram& a, const Diagram& b)
{
  const TS::Bottleneck_matching m = TS::bottleneck_matching(a, b);
  BOOST_REQUIRE(m.distance == TS::bottleneck_distance(a, b));
  if (m.distance == inf) {
    BOOST_REQUIRE(m.pairs.empty());
    return;
  }
  std::vector<int> used_a(a.size(), 0), used_b(b.size(), 0);
  double worst = 0;
  for (const auto& pr : m.pairs) {
    BOOST_REQUIRE((pr.first != no_point || pr.second != no_point));
    if (pr.first != no_point) {
      BOOST_REQUIRE(pr.first < a.size());
      ++used_a[pr.first];
    }
    if (pr.second != no_point) {
      BOOST_REQUIRE(pr.second < b.size());
      ++used_b[pr.second];
    }
    double c;
    if (pr.first == no_point) c = to_diagonal(b[pr.second]);
    else if (pr.second == no_point) c = to_diagonal(a[pr.first]);
    else {
      const auto &p = a[pr.first], &q = b[pr.second];
      BOOST_REQUIRE((p.second == inf) == (q.second == inf));
      c = p.second == inf ? std::abs(p.first - q.first) : cost(p, q);
    }
    BOOST_REQUIRE(c != inf);
    worst = std::max(worst, c);
  }
  for (int u : used_a) BOOST_REQUIRE(u == 1);
  for (int u : used_b) BOOST_REQUIRE(u == 1);
  BOOST_REQUIRE(worst == m.distance);
}

} // namespace

BOOST_AUTO_TEST_SUITE(bottleneck)

BOOST_AUTO_TEST_CASE(equals_brute_force_on_small_diagrams)
{
  std::mt19937_64 rng(20260101);
  const std::size_t rounds = 24000;
  std::size_t disagreements = 0, inexact = 0, literal_checks = 0, with_essential = 0, on_grid = 0;
  for (std::size_t round = 0; round < rounds; ++round) {
    const auto ab = random_pair(rng, 7, round);
    const Diagram &a = ab.first, &b = ab.second;
    // The literal reduced graph has 2^(na + nb) subsets: only for the smaller cases.
    const bool literal = a.size() + b.size() <= 10;
    literal_checks += literal;
    with_essential += round % 4 == 1;
    on_grid += round % 3 == 0;
    const double expected = brute_force(a, b, literal);
    const double got = TS::bottleneck_distance(a, b);
    const bool close = (got == inf && expected == inf) || std::abs(got - expected) <= 1e-12;
    if (!close) {
      ++disagreements;
      BOOST_TEST_MESSAGE("disagreement, round " << round << ": " << got << " instead of " << expected);
    }
    if (got != expected) ++inexact;
    check_matching(a, b);
  }
  BOOST_TEST_MESSAGE("bottleneck brute force: " << rounds << " pairs (" << on_grid << " on the integer grid, "
                     << with_essential << " with essential points, " << literal_checks
                     << " also checked on the literal reduced graph): " << disagreements << " disagreements, "
                     << inexact << " not bitwise equal");
  BOOST_TEST(disagreements == 0u);
  BOOST_TEST(inexact == 0u);
}

BOOST_AUTO_TEST_CASE(equals_reference_on_larger_diagrams)
{
  // Large enough for a kd-tree of many nodes, many layers and warm starts.
  std::mt19937_64 rng(77);
  std::size_t disagreements = 0, rounds = 0;
  for (std::size_t round = 0; round < 300; ++round, ++rounds) {
    const std::size_t max_size = round < 200 ? 40 : 160;
    const auto ab = random_pair(rng, max_size, round);
    const double expected = reference_distance(ab.first, ab.second);
    const double got = TS::bottleneck_distance(ab.first, ab.second);
    if (got != expected) {
      ++disagreements;
      BOOST_TEST_MESSAGE("disagreement, round " << round << ": " << got << " instead of " << expected);
    }
    if (round % 10 == 0) check_matching(ab.first, ab.second);
  }
  BOOST_TEST_MESSAGE("bottleneck reference: " << rounds << " pairs of up to 160 points: " << disagreements
                     << " disagreements");
  BOOST_TEST(disagreements == 0u);
}

BOOST_AUTO_TEST_CASE(many_equal_points)
{
  // Clusters of identical points and points on the diagonal: many ties at every level.
  std::mt19937_64 rng(5);
  std::uniform_int_distribution<int> pick(0, 2);
  for (std::size_t round = 0; round < 50; ++round) {
    Diagram a, b;
    const std::size_t n = 200 + round;
    for (std::size_t k = 0; k < n; ++k) {
      const double s = pick(rng);
      a.emplace_back(s, s + pick(rng));
      b.emplace_back(s, s + pick(rng));
    }
    BOOST_TEST(TS::bottleneck_distance(a, b) == reference_distance(a, b));
  }
}

BOOST_AUTO_TEST_CASE(metric_axioms)
{
  std::mt19937_64 rng(11);
  for (std::size_t round = 0; round < 3000; ++round) {
    const std::size_t max_size = round % 10 == 0 ? 60 : 8;
    const bool grid = round % 3 == 0;
    std::uniform_int_distribution<std::size_t> size(0, max_size);
    Diagram a = random_diagram(rng, size(rng), grid), b = random_diagram(rng, size(rng), grid),
            c = random_diagram(rng, size(rng), grid);
    if (round % 5 == 0) {
      // The same number of essential points, so that all three are finite.
      add_essential_points(rng, a, 1, grid);
      add_essential_points(rng, b, 1, grid);
      add_essential_points(rng, c, 1, grid);
    }
    const double ab = TS::bottleneck_distance(a, b), ba = TS::bottleneck_distance(b, a);
    const double bc = TS::bottleneck_distance(b, c), ac = TS::bottleneck_distance(a, c);
    BOOST_REQUIRE(ab == ba);
    BOOST_REQUIRE(TS::bottleneck_distance(a, a) == 0.);
    BOOST_REQUIRE(ac <= ab + bc + 1e-12);
    BOOST_REQUIRE(ab <= ac + bc + 1e-12);
    // Only the multiset of points matters.
    Diagram shuffled = a;
    std::shuffle(shuffled.begin(), shuffled.end(), rng);
    BOOST_REQUIRE(TS::bottleneck_distance(shuffled, b) == ab);
  }
}

BOOST_AUTO_TEST_CASE(closed_forms_and_special_cases)
{
  const Diagram empty;
  BOOST_TEST(TS::bottleneck_distance(empty, empty) == 0.);
  BOOST_TEST(TS::bottleneck_distance(Diagram{{0, 4}}, empty) == 2.);
  BOOST_TEST(TS::bottleneck_distance(empty, Diagram{{1, 2}, {0, 6}}) == 3.);
  // Matched to each other (cost 1) rather than both to the diagonal (cost 2.5).
  BOOST_TEST(TS::bottleneck_distance(Diagram{{0, 5}}, Diagram{{1, 5}}) == 1.);
  // Points on the diagonal cost nothing.
  BOOST_TEST(TS::bottleneck_distance(Diagram{{3, 3}, {1, 1}}, empty) == 0.);
  // Essential points: by sorted births, and +inf for different numbers.
  BOOST_TEST(TS::bottleneck_distance(Diagram{{0, inf}, {5, inf}}, Diagram{{4, inf}, {1, inf}}) == 1.);
  BOOST_TEST(TS::bottleneck_distance(Diagram{{0, inf}, {0, 1}}, Diagram{{0, 1}}) == inf);
  BOOST_TEST(TS::bottleneck_distance(Diagram{{2, inf}, {0, 8}}, Diagram{{2.5, inf}}) == 4.);
  BOOST_TEST(TS::bottleneck_matching(Diagram{{0, inf}}, empty).pairs.empty());
  // A point whose death - birth overflows a double, though its half does not.
  BOOST_TEST(TS::bottleneck_distance(Diagram{{-1e308, 1e308}}, empty) == 1e308);
  BOOST_TEST(TS::bottleneck_matching(Diagram{{-1e308, 1e308}}, empty).pairs.size() == 1u);

  // Ranges of Persistence_point and of integer pairs.
  TS::Persistence_diagram pa(2), pb(1);
  pa[0].birth = 0; pa[0].death = 4;
  pa[1].birth = 7; pa[1].death = inf;
  pb[0].birth = 6; pb[0].death = inf;
  BOOST_TEST(TS::bottleneck_distance(pa, pb) == 2.);
  std::vector<std::pair<int, int> > ia = {{0, 4}, {1, 3}}, ib = {{0, 5}};
  BOOST_TEST(TS::bottleneck_distance(ia, ib) == 1.);
  BOOST_TEST(TS::bottleneck_distance(pa, Diagram{{0, 3.5}, {7.5, inf}}) == 0.5);

  // The output-iterator form.
  std::vector<std::pair<std::size_t, std::size_t> > pairs;
  const double d = TS::bottleneck_distance(Diagram{{0, 10}, {0, 1}, {2, inf}}, Diagram{{2, inf}, {1, 10}},
                                           std::back_inserter(pairs));
  BOOST_TEST(d == 1.);
  std::sort(pairs.begin(), pairs.end());
  const std::vector<std::pair<std::size_t, std::size_t> > expected = {{0, 1}, {1, no_point}, {2, 0}};
  BOOST_TEST((pairs == expected));
}

BOOST_AUTO_TEST_CASE(error_paths)
{
  const double nan = std::nan("");
  const Diagram good = {{0, 1}};
  const std::vector<Diagram> bad = {{{nan, 1}}, {{0, nan}}, {{0, 1}, {2, 1}}, {{inf, inf}}, {{-inf, 1}}, {{-inf, inf}}};
  for (const Diagram& d : bad) {
    BOOST_CHECK_THROW(TS::bottleneck_distance(d, good), std::invalid_argument);
    BOOST_CHECK_THROW(TS::bottleneck_distance(good, d), std::invalid_argument);
    BOOST_CHECK_THROW(TS::bottleneck_matching(d, Diagram()), std::invalid_argument);
  }
}

// Theorem 3.2: |X - Y|_inf <= 2 d_b for the vectors of two diagrams; with the
// log scaling, d_b is taken between the scaled diagrams.
BOOST_AUTO_TEST_CASE(signature_stability)
{
  std::mt19937_64 rng(32);
  std::uniform_real_distribution<double> unit(0, 1);
  const std::vector<std::size_t> dimensions = {1, 2, 3, 6, 10, 25, 60};
  auto log_scaled = [](Diagram d) {
    for (auto& p : d) {
      p.first = std::log1p(p.first);
      p.second = p.second == inf ? inf : std::log1p(p.second);
    }
    return d;
  };
  auto vector_of = [](const Diagram& d, std::size_t D, bool use_log, bool ecc, double radius = inf) {
    std::vector<double> v;
    TS::signature_vector(d, std::back_inserter(v),
                         TS::parameters::signature_dimension(D).use_log_scaling(use_log).add_eccentricity_term(ecc)
                             .ball_radius(radius));
    return v;
  };
  // The factor 2 is reached: two points closer to each other than to the
  // diagonal, moved apart by 0.25 each.
  {
    const Diagram a = {{0, 10}, {1, 11}}, b = {{-0.25, 9.75}, {1.25, 11.25}};
    const double db = TS::bottleneck_distance(a, b);
    BOOST_TEST(db == 0.25);
    BOOST_TEST(vector_of(b, 1, false, false)[0] - vector_of(a, 1, false, false)[0] == 2 * db);
  }
  std::size_t checks = 0;
  double tightest = inf;
  for (std::size_t round = 0; round < 2000; ++round) {
    const bool grid = round % 3 == 0;
    const std::size_t n = std::uniform_int_distribution<std::size_t>(0, round % 10 == 0 ? 80 : 12)(rng);
    Diagram a = random_diagram(rng, n, grid), b;
    if (round % 2 == 0) {
      // A small perturbation of a: the interesting regime, where d_b is small.
      const double eps = grid ? 1 : 0.02;
      for (const auto& p : a) {
        if (unit(rng) < 0.1) continue; // dropped
        double x = p.first + eps * (unit(rng) - 0.5), y = p.second + eps * (unit(rng) - 0.5);
        x = std::max(x, 0.);
        b.emplace_back(x, std::max(x, y));
      }
      if (unit(rng) < 0.5) b.emplace_back(0.5, 0.5 + eps * unit(rng));
    } else {
      b = random_diagram(rng, std::uniform_int_distribution<std::size_t>(0, 12)(rng), grid);
    }
    if (round % 4 != 3) { // every diagram of a base vertex has one essential point
      a.emplace_back(grid ? 5. : 2 + unit(rng), inf);
      b.emplace_back(grid ? 5. : 2 + unit(rng), inf);
    }
    for (int use_log = 0; use_log < 2; ++use_log) {
      const double db = use_log ? TS::bottleneck_distance(log_scaled(a), log_scaled(b))
                                : TS::bottleneck_distance(a, b);
      // Local signatures (a ball radius) are bounded by the bottleneck distance of the whole diagrams.
      const double radius = round % 5 == 0 ? inf : (grid ? double(rng() % 8) : 10 * unit(rng));
      for (std::size_t D : dimensions)
        for (int ecc = 0; ecc < 2; ++ecc) {
          const std::vector<double> x = vector_of(a, D, use_log != 0, ecc != 0, radius),
                                    y = vector_of(b, D, use_log != 0, ecc != 0, radius);
          double gap = 0;
          for (std::size_t k = 0; k < D; ++k) gap = std::max(gap, std::abs(x[k] - y[k]));
          BOOST_REQUIRE(gap <= 2 * db + 1e-12);
          if (gap > 0) tightest = std::min(tightest, 2 * db - gap);
          ++checks;
        }
    }
  }
  BOOST_TEST_MESSAGE("signature stability: " << checks << " vector pairs, smallest slack " << tightest);
}

BOOST_AUTO_TEST_SUITE_END()
