// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_TOPOLOGICAL_SIGNATURES_3_INTERNAL_BASE_VERTEX_GROUPS_H
#define CGAL_TOPOLOGICAL_SIGNATURES_3_INTERNAL_BASE_VERTEX_GROUPS_H

#include <CGAL/Topological_signatures_3/internal/Compact_graph.h>

#include <cstddef>
#include <vector>

namespace CGAL {
namespace Topological_signatures_3 {
namespace internal {

/// A partition of the positions of a list of base vertices into groups:
/// group `i` is `positions[offsets[i] .. offsets[i + 1])`.
struct Base_vertex_groups
{
  std::vector<std::size_t> positions;
  std::vector<std::size_t> offsets{0};

  std::size_t size() const { return offsets.size() - 1; }
};

/// Groups the positions `0 .. vertex_at.size()` of a base vertex list
/// (`vertex_at[p]`: the vertex index at position `p`) into groups of at most
/// `size` positions whose vertices are close on the graph, for a batched
/// shortest-path solver.  Each group starts at the first position not yet
/// taken and takes the other positions of its vertex, then those of its
/// neighbours, then of theirs (two rings, at most 64 vertices looked at).
/// Deterministic: a function of the graph and the list only, so that the
/// results never depend on the number of threads.  With `size` 1, every
/// position is its own group, in order.
inline Base_vertex_groups group_base_vertices(const Compact_graph& graph, const std::vector<std::size_t>& vertex_at,
                                              std::size_t size)
{
  typedef Compact_graph::Index Index;
  const std::size_t n = graph.number_of_vertices(), count = vertex_at.size();
  Base_vertex_groups groups;
  groups.positions.reserve(count);
  groups.offsets.reserve(count + 1);
  if (size <= 1) {
    for (std::size_t p = 0; p < count; ++p) {
      groups.positions.push_back(p);
      groups.offsets.push_back(p + 1);
    }
    return groups;
  }
  // The positions of each vertex, by increasing position; `next[v]`: the first not taken.
  std::vector<std::size_t> first(n + 1, 0), at(count);
  for (std::size_t p = 0; p < count; ++p) ++first[vertex_at[p] + 1];
  for (std::size_t v = 0; v < n; ++v) first[v + 1] += first[v];
  std::vector<std::size_t> next(first.begin(), first.end() - 1);
  for (std::size_t p = 0; p < count; ++p) at[next[vertex_at[p]]++] = p;
  next.assign(first.begin(), first.end() - 1);
  std::vector<bool> taken(count, false);
  std::vector<std::size_t> seen(n, count); // the group that last looked at the vertex
  std::vector<Index> ring, next_ring;

  for (std::size_t p = 0; p < count; ++p) {
    if (taken[p]) continue;
    const std::size_t group = groups.size(), begin = groups.positions.size();
    auto full = [&] { return groups.positions.size() - begin >= size; };
    auto take_from = [&](std::size_t v) {
      while (!full() && next[v] < first[v + 1]) {
        const std::size_t q = at[next[v]++];
        if (taken[q]) continue;
        taken[q] = true;
        groups.positions.push_back(q);
      }
    };
    taken[p] = true;
    groups.positions.push_back(p);
    const std::size_t c = vertex_at[p];
    seen[c] = group;
    take_from(c);
    ring.assign(1, static_cast<Index>(c));
    std::size_t looked = 1;
    for (int depth = 0; depth < 2 && !full() && looked < 64; ++depth) {
      next_ring.clear();
      for (Index u : ring)
        for (Index e = graph.offsets[u]; e < graph.offsets[u + 1] && !full() && looked < 64; ++e) {
          const Index v = graph.targets[e];
          if (seen[v] == group) continue;
          seen[v] = group;
          ++looked;
          take_from(v);
          next_ring.push_back(v);
        }
      ring.swap(next_ring);
    }
    groups.offsets.push_back(groups.positions.size());
  }
  return groups;
}

} // namespace internal
} // namespace Topological_signatures_3
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIGNATURES_3_INTERNAL_BASE_VERTEX_GROUPS_H
