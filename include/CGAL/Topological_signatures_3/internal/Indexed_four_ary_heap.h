// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_TOPOLOGICAL_SIGNATURES_3_INTERNAL_INDEXED_FOUR_ARY_HEAP_H
#define CGAL_TOPOLOGICAL_SIGNATURES_3_INTERNAL_INDEXED_FOUR_ARY_HEAP_H

#include <CGAL/Topological_signatures_3/internal/Compact_graph.h>

#include <algorithm>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Topological_signatures_3 {
namespace internal {

/// A 4-ary min-heap of vertex indices whose keys and heap positions live in the
/// solver's per-vertex state array: `KeyOf::key(state[v])` is the key of `v`,
/// `state[v].position` its place in the heap, kept up to date by every move, so
/// that a decrease-key is a sift-up from that place.  (Measured on
/// mannequin-devil: this layout beats a heap of (key, vertex) entries, a lazy
/// binary heap, a radix heap and a bucket queue of width half the shortest edge.)
template <typename KeyOf>
class Indexed_four_ary_heap
{
public:
  typedef Compact_graph::Index Index;

  void reserve(std::size_t n)
  {
    if (m_heap.size() < n) m_heap.resize(n);
  }
  std::size_t size() const { return m_size; }
  bool empty() const { return m_size == 0; }
  Index top() const { return m_heap[0]; }

  template <typename State>
  void push(Index v, State* state)
  {
    sift_up(m_size++, v, KeyOf::key(state[v]), state);
  }

  /// After the key of `v`, in the heap, has decreased.
  template <typename State>
  void decrease(Index v, State* state)
  {
    sift_up(state[v].position, v, KeyOf::key(state[v]), state);
  }

  /// `push(v)` when `v` is not in the heap, `decrease(v)` when it is: one
  /// sift-up either way, chosen without a branch.
  template <typename State>
  void push_or_decrease(Index v, bool in_heap, State* state)
  {
    const std::size_t place = in_heap ? state[v].position : m_size;
    m_size += !in_heap;
    sift_up(place, v, KeyOf::key(state[v]), state);
  }

  /// Removes the top; its position is left for the caller to overwrite.
  template <typename State>
  void pop(State* state)
  {
    --m_size;
    if (m_size > 0) {
      const Index last = m_heap[m_size];
      sift_down(last, KeyOf::key(state[last]), state);
    }
  }

  void clear() { m_size = 0; }

private:
  std::vector<Index> m_heap;
  std::size_t m_size = 0;

  template <typename State>
  void sift_up(std::size_t i, Index v, double key, State* state)
  {
    Index* heap = m_heap.data();
    while (i > 0) {
      const std::size_t parent = (i - 1) / 4;
      const Index p = heap[parent];
      if (KeyOf::key(state[p]) <= key) break;
      heap[i] = p;
      state[p].position = static_cast<Index>(i);
      i = parent;
    }
    heap[i] = v;
    state[v].position = static_cast<Index>(i);
  }

  template <typename State>
  void sift_down(Index v, double key, State* state)
  {
    Index* heap = m_heap.data();
    const std::size_t size = m_size;
    std::size_t i = 0;
    // Nodes below `full` have four children: one loop test per level for them.
    const std::size_t full = size >= 5 ? (size - 5) / 4 + 1 : 0;
    while (i < full) {
      const std::size_t first = 4 * i + 1;
      // A tournament without branches (their outcome is random), the first
      // minimum winning ties as a left-to-right scan would.
      const double k0 = KeyOf::key(state[heap[first]]), k1 = KeyOf::key(state[heap[first + 1]]);
      const double k2 = KeyOf::key(state[heap[first + 2]]), k3 = KeyOf::key(state[heap[first + 3]]);
      const std::size_t right01 = k1 < k0, right23 = k3 < k2;
      const double m01 = std::min(k0, k1), m23 = std::min(k2, k3);
      const std::size_t right = m23 < m01;
      const std::size_t best = first + right01 + right * (2 + right23 - right01);
      if (key <= std::min(m01, m23)) break;
      heap[i] = heap[best];
      state[heap[i]].position = static_cast<Index>(i);
      i = best;
    }
    if (i >= full && 4 * i + 1 < size) { // the one node with one to three children
      std::size_t best = 4 * i + 1;
      double best_key = KeyOf::key(state[heap[best]]);
      for (std::size_t c = best + 1; c < size; ++c) {
        const double k = KeyOf::key(state[heap[c]]);
        if (k < best_key) {
          best_key = k;
          best = c;
        }
      }
      if (best_key < key) {
        heap[i] = heap[best];
        state[heap[i]].position = static_cast<Index>(i);
        i = best;
      }
    }
    heap[i] = v;
    state[v].position = static_cast<Index>(i);
  }
};

} // namespace internal
} // namespace Topological_signatures_3
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIGNATURES_3_INTERNAL_INDEXED_FOUR_ARY_HEAP_H
