// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_TOPOLOGICAL_SIGNATURES_3_INTERNAL_BOTTLENECK_MATCHER_H
#define CGAL_TOPOLOGICAL_SIGNATURES_3_INTERNAL_BOTTLENECK_MATCHER_H

#include <CGAL/Topological_signatures_3/Persistence_diagram.h>
#include <CGAL/Topological_signatures_3/internal/Linf_kd_tree.h>

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <random>
#include <utility>
#include <vector>

namespace CGAL {
namespace Topological_signatures_3 {
namespace internal {

/// The finite points of two diagrams: coordinates and distances to the diagonal.
struct Finite_points
{
  std::vector<double> birth, death, to_diagonal;
  std::size_t size() const { return birth.size(); }
  void push_back(double b, double d)
  {
    birth.push_back(b);
    death.push_back(d);
    to_diagonal.push_back(half_difference(b, d));
  }
};

/// A matching of the standard reduction of the bottleneck problem to a
/// bipartite graph.  Left vertices: `a_i` (i < na), then the diagonal copies
/// `b'_j` (index na + j); right vertices: `b_j` (j < nb), then the diagonal
/// copies `a'_i` (index nb + i).  At a threshold `e`, the edges are `a_i b_j`
/// (distance <= e), `a_i a'_i` and `b'_j b_j` (distance to the diagonal <= e),
/// and every `b'_j a'_i` (two diagonal points, cost 0).
struct Reduced_matching
{
  std::vector<int> mate_left, mate_right;
  std::size_t size = 0;
};

/// Hopcroft-Karp on the reduced graph at a threshold, with the edges found by
/// l-infinity queries in a kd-tree of the points of B instead of being listed,
/// and the complete bipartite graph of the diagonal copies handled as one block.
class Reduced_hopcroft_karp
{
public:
  Reduced_hopcroft_karp(const Finite_points& a, const Finite_points& b, Linf_kd_tree& tree_b)
    : a_(a), b_(b), tree_b_(tree_b), na_(int(a.size())), nb_(int(b.size()))
  {}

  int vertex_count() const { return na_ + nb_; }

  Reduced_matching empty_matching() const
  {
    Reduced_matching m;
    m.mate_left.assign(na_ + nb_, -1);
    m.mate_right.assign(na_ + nb_, -1);
    return m;
  }

  /// Every point matched to the diagonal, valid from `max to_diagonal` on.
  Reduced_matching diagonal_matching() const
  {
    Reduced_matching m = empty_matching();
    for (int i = 0; i < na_; ++i) link(m, i, nb_ + i);
    for (int j = 0; j < nb_; ++j) link(m, na_ + j, j);
    return m;
  }

  /// The edges of `m` that remain at threshold `e`.
  Reduced_matching restricted(const Reduced_matching& m, double e) const
  {
    Reduced_matching r = empty_matching();
    for (int l = 0; l < na_ + nb_; ++l) {
      const int t = m.mate_left[l];
      if (t < 0) continue;
      bool keep;
      if (l >= na_) keep = t >= nb_ || b_.to_diagonal[t] <= e; // b'_j a'_i always stays
      else if (t >= nb_) keep = a_.to_diagonal[l] <= e;
      else keep = linf_distance(a_.birth[l], a_.death[l], b_.birth[t], b_.death[t]) <= e;
      if (keep) link(r, l, t);
    }
    return r;
  }

  /// Makes `m`, a matching of the graph at some threshold <= `e`, a maximum
  /// matching of the graph at `e`.  Returns whether it is perfect.
  bool maximize(double e, Reduced_matching& m)
  {
    e_ = e;
    greedy(m);
    const std::size_t perfect = std::size_t(na_ + nb_);
    // A phase after a successful BFS always augments; the check only guards
    // against an endless loop should that ever fail.
    while (m.size < perfect && layer(m))
      if (!augment_along_layers(m)) break;
    return m.size == perfect;
  }

private:
  static constexpr int unvisited = INT_MAX;
  static constexpr int removed = -1;

  static void link(Reduced_matching& m, int l, int r)
  {
    m.mate_left[l] = r;
    m.mate_right[r] = l;
    ++m.size;
  }

  // Cheap start: free points go to their free diagonal copies, and the free
  // diagonal copies of both sides pair up.
  void greedy(Reduced_matching& m)
  {
    for (int i = 0; i < na_; ++i)
      if (m.mate_left[i] < 0 && m.mate_right[nb_ + i] < 0 && a_.to_diagonal[i] <= e_) link(m, i, nb_ + i);
    for (int j = 0; j < nb_; ++j)
      if (m.mate_left[na_ + j] < 0 && m.mate_right[j] < 0 && b_.to_diagonal[j] <= e_) link(m, na_ + j, j);
    int i = 0;
    for (int j = 0; j < nb_; ++j) {
      if (m.mate_left[na_ + j] >= 0) continue;
      while (i < na_ && m.mate_right[nb_ + i] >= 0) ++i;
      if (i == na_) break;
      link(m, na_ + j, nb_ + i);
    }
  }

  // BFS from the free left vertices.  A right vertex gets the layer of the left
  // vertex that reaches it first (its key in the tree for b_j, `a_layer_` for
  // a'_i); its mate gets the next layer.  Returns whether a free right vertex
  // is reachable; `last_layer_` is then the layer of the first one.
  bool layer(const Reduced_matching& m)
  {
    const int inf = INT_MAX;
    tree_b_.reset_keys(unvisited);
    a_layer_.assign(na_, unvisited);
    dist_.assign(na_ + nb_, inf);
    queue_.clear();
    roots_.clear();
    for (int l = 0; l < na_ + nb_; ++l)
      if (m.mate_left[l] < 0) {
        dist_[l] = 0;
        queue_.push_back(l);
        roots_.push_back(l);
      }
    last_layer_ = inf;
    diagonal_layer_ = -1;
    diagonal_list_.clear();
    diagonal_next_ = 0;
    auto reach = [&](int r, int d) {
      const int mate = m.mate_right[r];
      if (mate < 0) {
        if (last_layer_ == inf) last_layer_ = d;
      } else {
        dist_[mate] = d + 1;
        queue_.push_back(mate);
      }
    };
    for (std::size_t head = 0; head < queue_.size(); ++head) {
      const int l = queue_[head];
      const int d = dist_[l];
      if (d > last_layer_) break; // the queue is in layer order
      if (l < na_) {
        tree_b_.take_all(a_.birth[l], a_.death[l], e_, unvisited, d, [&](std::size_t j) { reach(int(j), d); });
        if (a_layer_[l] == unvisited && a_.to_diagonal[l] <= e_) {
          a_layer_[l] = d;
          reach(nb_ + l, d);
        }
      } else {
        const int j = l - na_;
        if (b_.to_diagonal[j] <= e_ && tree_b_.key(j) == unvisited) {
          tree_b_.set_key(j, d);
          reach(j, d);
        }
        // All diagonal copies of A are neighbours of every b'_j: the first b'_j
        // reached takes all of them, later ones find them visited.
        if (diagonal_layer_ < 0) {
          diagonal_layer_ = d;
          for (int i = 0; i < na_; ++i)
            if (a_layer_[i] == unvisited) {
              a_layer_[i] = d;
              diagonal_list_.push_back(i);
              reach(nb_ + i, d);
            }
        }
      }
    }
    // The points of B that the BFS did not reach are no candidates for the
    // DFS: drop them, so that the queries prune their subtrees.
    if (last_layer_ != inf) tree_b_.lower_keys(unvisited, removed);
    return last_layer_ != inf;
  }

  // A right neighbour of `l` in the next layer, not used yet in this phase,
  // marked used; -1 if none.  Every neighbour of a left vertex of layer d has a
  // layer <= d (the BFS visited it), so "key >= d" selects layer d exactly.
  int next_neighbour(int l, int d)
  {
    if (l < na_) {
      if (a_layer_[l] == d && a_.to_diagonal[l] <= e_) {
        a_layer_[l] = removed;
        return nb_ + l;
      }
      const std::size_t j = tree_b_.take_one(a_.birth[l], a_.death[l], e_, d, removed);
      return j == Linf_kd_tree::npos ? -1 : int(j);
    }
    const int j = l - na_;
    if (b_.to_diagonal[j] <= e_ && tree_b_.key(j) == d) {
      tree_b_.set_key(j, removed);
      return j;
    }
    if (d == diagonal_layer_) {
      // One cursor for all b'_j: a copy that failed or was used for one of them
      // is of no use for another in this phase.
      while (diagonal_next_ < diagonal_list_.size()) {
        const int i = diagonal_list_[diagonal_next_++];
        if (a_layer_[i] == d) {
          a_layer_[i] = removed;
          return nb_ + i;
        }
      }
    }
    return -1;
  }

  // Vertex-disjoint shortest augmenting paths by an iterative DFS on the
  // layers.  Returns whether it found one.
  bool augment_along_layers(Reduced_matching& m)
  {
    const std::size_t before = m.size;
    for (int root : roots_) {
      path_left_.assign(1, root);
      path_right_.clear();
      while (!path_left_.empty()) {
        const int l = path_left_.back();
        const int d = dist_[l];
        const int r = d <= last_layer_ ? next_neighbour(l, d) : -1;
        if (r < 0) {
          path_left_.pop_back();
          if (!path_right_.empty()) path_right_.pop_back();
          continue;
        }
        path_right_.push_back(r);
        const int mate = m.mate_right[r];
        if (mate < 0) {
          for (std::size_t t = 0; t < path_left_.size(); ++t) {
            m.mate_left[path_left_[t]] = path_right_[t];
            m.mate_right[path_right_[t]] = path_left_[t];
          }
          ++m.size;
          break;
        }
        path_left_.push_back(mate);
      }
    }
    return m.size > before;
  }

  const Finite_points& a_;
  const Finite_points& b_;
  Linf_kd_tree& tree_b_;
  const int na_, nb_;
  double e_ = 0;
  std::vector<int> a_layer_, dist_, queue_, roots_, path_left_, path_right_, diagonal_list_;
  std::size_t diagonal_next_ = 0;
  int last_layer_ = 0, diagonal_layer_ = -1;
};

/// The bottleneck distance between the finite parts `a` and `b`, exactly: the
/// least candidate value (a distance of two points, or of a point to the
/// diagonal) at which the reduced graph has a perfect matching.  The candidates
/// are never all listed: an interval (lo, hi] known to hold the answer is
/// narrowed by matching tests at random candidates drawn from it (counted and
/// drawn by kd-tree queries), and the last few thousand are sorted and
/// searched.  Each test starts from a matching valid at its threshold: the
/// maximum matching of the current `lo`, or what remains of the perfect
/// matching of the current `hi`, whichever is larger.
/// `matching`, if not null, receives the pairs (index in a or -1, index in b or -1).
inline double finite_bottleneck(const Finite_points& a, const Finite_points& b,
                                std::vector<std::pair<int, int>>* matching)
{
  const std::size_t na = a.size(), nb = b.size();
  if (na + nb == 0) return 0;
  const double inf = std::numeric_limits<double>::infinity();

  Linf_kd_tree tree_a, tree_b;
  tree_a.build(a.birth, a.death);
  tree_b.build(b.birth, b.death);
  Reduced_hopcroft_karp matcher(a, b, tree_b);

  // Candidates that are distances to the diagonal, sorted.
  std::vector<double> diagonal(a.to_diagonal);
  diagonal.insert(diagonal.end(), b.to_diagonal.begin(), b.to_diagonal.end());
  std::sort(diagonal.begin(), diagonal.end());

  // hi: all points to the diagonal is a perfect matching.  lo: every point
  // costs at least the smaller of its distance to the diagonal and to its
  // nearest neighbour in the other diagram.
  double hi = diagonal.back();
  double lower = 0;
  for (std::size_t i = 0; i < na; ++i)
    lower = (std::max)(lower, (std::min)(a.to_diagonal[i], tree_b.nearest_distance(a.birth[i], a.death[i])));
  for (std::size_t j = 0; j < nb; ++j)
    lower = (std::max)(lower, (std::min)(b.to_diagonal[j], tree_a.nearest_distance(b.birth[j], b.death[j])));

  Reduced_matching lo_matching = matcher.empty_matching();
  Reduced_matching hi_matching = matcher.diagonal_matching();
  double lo = -inf;
  // Test at `e` in (lo, hi): narrows the interval, keeps the two matchings.
  // The start is the larger of the maximum matching at lo and of what remains
  // at `e` of the perfect matching at hi: fewer augmenting phases either way.
  auto feasible = [&](double e) {
    Reduced_matching m = matcher.restricted(hi_matching, e);
    if (m.size < lo_matching.size) m = lo_matching;
    if (matcher.maximize(e, m)) {
      hi = e;
      hi_matching.mate_left.swap(m.mate_left);
      hi_matching.mate_right.swap(m.mate_right);
      hi_matching.size = m.size;
      return true;
    }
    lo = e;
    lo_matching.mate_left.swap(m.mate_left);
    lo_matching.mate_right.swap(m.mate_right);
    lo_matching.size = m.size;
    return false;
  };

  // lower == hi: the diagonal matching is optimal.
  const bool done = lower >= hi || feasible(lower);

  // Binary search for the least feasible value among sorted candidates; with
  // `gallop`, first an exponential search from the smallest value, for the
  // answer is usually much closer to the lower bound than to the first upper
  // bound, and tests at small thresholds are also the cheap ones.
  auto search_sorted = [&](std::vector<double>& values, bool gallop) {
    std::sort(values.begin(), values.end());
    values.erase(std::unique(values.begin(), values.end()), values.end());
    std::size_t first = 0, last = values.size(); // the answer is in values[first, last) or is hi
    for (std::size_t step = 1; gallop && first < last; step *= 2) {
      const std::size_t probe = (std::min)(first + step - 1, last - 1);
      if (feasible(values[probe])) {
        last = probe;
        break;
      }
      first = probe + 1;
    }
    while (first < last) {
      const std::size_t mid = first + (last - first) / 2;
      if (feasible(values[mid])) last = mid;
      else first = mid + 1;
    }
  };

  const std::size_t enumerate_below = (std::max)(std::size_t(2048), 4 * (na + nb));
  std::mt19937_64 random(0x5eed ^ (na * 1000003u + nb));
  std::vector<std::size_t> row_count(na), row_start(na + 1);
  std::vector<double> values;
  bool first_round = true;
  while (!done) {
    // Count the candidates strictly inside (lo, hi).
    const std::size_t diagonal_first = std::size_t(std::upper_bound(diagonal.begin(), diagonal.end(), lo) - diagonal.begin());
    const std::size_t diagonal_last = std::size_t(std::lower_bound(diagonal.begin(), diagonal.end(), hi) - diagonal.begin());
    const std::size_t diagonal_count = diagonal_last > diagonal_first ? diagonal_last - diagonal_first : 0;
    row_start[0] = diagonal_count;
    for (std::size_t i = 0; i < na; ++i) {
      row_count[i] = tree_b.count_between(a.birth[i], a.death[i], lo, hi);
      row_start[i + 1] = row_start[i] + row_count[i];
    }
    const std::size_t total = row_start[na];
    if (total == 0) break;

    values.clear();
    if (total <= enumerate_below) {
      values.assign(diagonal.begin() + diagonal_first, diagonal.begin() + diagonal_last);
      for (std::size_t i = 0; i < na; ++i)
        if (row_count[i] > 0)
          tree_b.for_each_between(a.birth[i], a.death[i], lo, hi, [&](double d) { values.push_back(d); });
      search_sorted(values, first_round);
      break;
    }
    // Draw candidates uniformly among the `total` ones, about two per
    // `enumerate_below`, so that the interval between two consecutive draws is
    // expected to be small enough to be listed next time.
    const std::size_t draws = (std::min)(std::size_t(1023), (std::max)(std::size_t(15), 2 * total / enumerate_below));
    std::vector<std::size_t> ranks(draws);
    std::uniform_int_distribution<std::size_t> uniform(0, total - 1);
    for (std::size_t& r : ranks) r = uniform(random);
    std::sort(ranks.begin(), ranks.end());
    std::size_t next = 0;
    for (; next < draws && ranks[next] < diagonal_count; ++next)
      values.push_back(diagonal[diagonal_first + ranks[next]]);
    for (std::size_t i = 0; i < na && next < draws; ++i) {
      if (ranks[next] >= row_start[i + 1]) continue;
      // The rows are listed in a fixed order, so rank -> value is a bijection.
      std::size_t k = row_start[i];
      tree_b.for_each_between(a.birth[i], a.death[i], lo, hi, [&](double d) {
        while (next < draws && ranks[next] == k) {
          values.push_back(d);
          ++next;
        }
        ++k;
      });
    }
    search_sorted(values, first_round);
    first_round = false;
  }

  if (matching) {
    matching->clear();
    for (std::size_t i = 0; i < na; ++i) {
      const int r = hi_matching.mate_left[i];
      matching->emplace_back(int(i), r < int(nb) ? r : -1);
    }
    for (std::size_t j = 0; j < nb; ++j)
      if (hi_matching.mate_right[j] >= int(na)) matching->emplace_back(-1, int(j));
  }
  return hi;
}

} // namespace internal
} // namespace Topological_signatures_3
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIGNATURES_3_INTERNAL_BOTTLENECK_MATCHER_H
