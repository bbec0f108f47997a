// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

// Times bottleneck_distance() on random diagrams of 100 to 5,000 points, next
// to a simple baseline in the same run: every candidate value listed and
// sorted, and a binary search with a plain Hopcroft-Karp on the listed reduced
// graph.  Prints the median time per distance and checks that both agree.
//
// Usage: bottleneck_benchmark [max_points (default 5000)]

#include <CGAL/Topological_signatures_3/bottleneck_distance.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <random>
#include <utility>
#include <vector>

namespace TS = CGAL::Topological_signatures_3;
typedef std::vector<std::pair<double, double> > Diagram;

// A realistic mix: births uniform in [0, 1], most points close to the diagonal
// (exponential persistence of mean 0.05, the noise), some far from it
// (uniform persistence in [0, 1], the features).
Diagram random_diagram(std::mt19937_64& rng, std::size_t n)
{
  std::uniform_real_distribution<double> unit(0, 1);
  std::exponential_distribution<double> noise(20.0);
  Diagram d;
  for (std::size_t k = 0; k < n; ++k) {
    const double b = unit(rng);
    d.emplace_back(b, b + (unit(rng) < 0.7 ? noise(rng) : unit(rng)));
  }
  return d;
}

// ---------------------------------------------------------------- baseline

double cost(const std::pair<double, double>& p, const std::pair<double, double>& q)
{
  return (std::max)(std::abs(p.first - q.first), std::abs(p.second - q.second));
}

class Plain_hopcroft_karp
{
public:
  // Left vertices: points of A then diagonal copies of B; right: points of B
  // then diagonal copies of A.  The graph is listed in full (compressed rows).
  bool perfect(const Diagram& a, const Diagram& b, double e)
  {
    const int na = int(a.size()), nb = int(b.size()), n = na + nb;
    start_.assign(n + 1, 0);
    target_.clear();
    for (int i = 0; i < na; ++i) {
      for (int j = 0; j < nb; ++j)
        if (cost(a[i], b[j]) <= e) target_.push_back(j);
      if ((a[i].second - a[i].first) / 2 <= e) target_.push_back(nb + i);
      start_[i + 1] = int(target_.size());
    }
    for (int j = 0; j < nb; ++j) {
      if ((b[j].second - b[j].first) / 2 <= e) target_.push_back(j);
      for (int i = 0; i < na; ++i) target_.push_back(nb + i);
      start_[na + j + 1] = int(target_.size());
    }
    mate_left_.assign(n, -1);
    mate_right_.assign(n, -1);
    int size = 0;
    while (bfs(n))
      for (int l = 0; l < n; ++l)
        if (mate_left_[l] < 0 && dfs(l)) ++size;
    return size == n;
  }

private:
  bool bfs(int n)
  {
    const int inf = std::numeric_limits<int>::max();
    dist_.assign(n, inf);
    std::vector<int> queue;
    for (int l = 0; l < n; ++l)
      if (mate_left_[l] < 0) {
        dist_[l] = 0;
        queue.push_back(l);
      }
    bool found = false;
    for (std::size_t h = 0; h < queue.size(); ++h) {
      const int l = queue[h];
      for (int k = start_[l]; k < start_[l + 1]; ++k) {
        const int m = mate_right_[target_[k]];
        if (m < 0) found = true;
        else if (dist_[m] == inf) {
          dist_[m] = dist_[l] + 1;
          queue.push_back(m);
        }
      }
    }
    return found;
  }
  bool dfs(int l)
  {
    for (int k = start_[l]; k < start_[l + 1]; ++k) {
      const int r = target_[k], m = mate_right_[r];
      if (m < 0 || (dist_[m] == dist_[l] + 1 && dfs(m))) {
        mate_left_[l] = r;
        mate_right_[r] = l;
        return true;
      }
    }
    dist_[l] = std::numeric_limits<int>::max();
    return false;
  }

  std::vector<int> start_, target_, mate_left_, mate_right_, dist_;
};

double baseline_distance(const Diagram& a, const Diagram& b)
{
  std::vector<double> candidates;
  candidates.reserve(a.size() * b.size() + a.size() + b.size());
  for (const auto& p : a) candidates.push_back((p.second - p.first) / 2);
  for (const auto& q : b) candidates.push_back((q.second - q.first) / 2);
  for (const auto& p : a)
    for (const auto& q : b) candidates.push_back(cost(p, q));
  if (candidates.empty()) return 0;
  std::sort(candidates.begin(), candidates.end());
  candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
  Plain_hopcroft_karp matcher;
  std::size_t first = 0, last = candidates.size() - 1; // the largest is always feasible
  while (first < last) {
    const std::size_t mid = (first + last) / 2;
    if (matcher.perfect(a, b, candidates[mid])) last = mid;
    else first = mid + 1;
  }
  return candidates[first];
}

// ---------------------------------------------------------------- timing

template <typename F>
double milliseconds(F&& f)
{
  const auto start = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

double median(std::vector<double> v)
{
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

int main(int argc, char** argv)
{
  const std::size_t max_points = argc > 1 ? std::strtoul(argv[1], nullptr, 10) : 5000;
  struct Size
  {
    std::size_t n, repetitions, baseline_repetitions;
  };
  const Size sizes[] = {{100, 51, 11}, {500, 21, 5}, {1000, 11, 3}, {5000, 5, 1}};
  std::printf("bottleneck_distance on two random diagrams of n points each (births uniform in [0, 1];\n"
              "persistence: 70%% exponential of mean 0.05, 30%% uniform in [0, 1]), median time per distance\n\n");
  std::printf("%6s %12s %14s %8s %14s %8s %9s\n", "n", "distance", "fast (ms)", "reps", "baseline (ms)", "reps",
              "speedup");
  bool all_agree = true;
  for (const Size& s : sizes) {
    if (s.n > max_points) break;
    std::mt19937_64 rng(1000 + s.n);
    std::vector<std::pair<Diagram, Diagram> > pairs;
    for (std::size_t r = 0; r < s.repetitions; ++r) {
      Diagram a = random_diagram(rng, s.n);
      Diagram b = random_diagram(rng, s.n);
      pairs.emplace_back(std::move(a), std::move(b));
    }
    std::vector<double> fast_times, baseline_times, results(s.repetitions);
    for (std::size_t r = 0; r < s.repetitions; ++r)
      fast_times.push_back(milliseconds([&] { results[r] = TS::bottleneck_distance(pairs[r].first, pairs[r].second); }));
    for (std::size_t r = 0; r < s.baseline_repetitions; ++r) {
      double d = 0;
      baseline_times.push_back(milliseconds([&] { d = baseline_distance(pairs[r].first, pairs[r].second); }));
      if (d != results[r]) {
        all_agree = false;
        std::printf("  DISAGREEMENT at n = %zu, repetition %zu: %.17g (fast) vs %.17g (baseline)\n", s.n, r,
                    results[r], d);
      }
    }
    const double fast = median(fast_times), baseline = median(baseline_times);
    std::printf("%6zu %12.6f %14.3f %8zu %14.3f %8zu %8.1fx\n", s.n, results[0], fast, s.repetitions, baseline,
                s.baseline_repetitions, baseline / fast);
    std::fflush(stdout);
  }
  std::printf("\n%s\n", all_agree ? "fast and baseline distances agree exactly" : "FAST AND BASELINE DISAGREE");
  return all_agree ? 0 : 1;
}
