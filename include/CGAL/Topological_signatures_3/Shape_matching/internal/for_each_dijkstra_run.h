// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_TOPOLOGICAL_SIGNATURES_3_SHAPE_MATCHING_INTERNAL_FOR_EACH_DIJKSTRA_RUN_H
#define CGAL_TOPOLOGICAL_SIGNATURES_3_SHAPE_MATCHING_INTERNAL_FOR_EACH_DIJKSTRA_RUN_H

#include <CGAL/Topological_signatures_3/internal/Compact_dijkstra_solver.h>
#include <CGAL/Topological_signatures_3/internal/Compact_graph.h>

#include <CGAL/tags.h>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>
#endif

#include <cstddef>
#include <memory>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Topological_signatures_3 {
namespace internal {

/// For each `i` in `[0, count)`, one Dijkstra run on `graph` from vertex
/// `source(i)`, then `visit(i, distances)`.  With `CGAL::Parallel_tag`, blocks
/// of `grain` runs on at most `threads` threads (0: all cores), one solver per
/// block: `visit` must only write what belongs to its `i`.
template <typename ConcurrencyTag, typename Source, typename Visit>
void for_each_dijkstra_run(const std::shared_ptr<const Compact_graph>& graph, std::size_t count, std::size_t grain,
                           std::size_t threads, Source source, Visit visit)
{
  auto run = [&](std::size_t begin, std::size_t end) {
    Compact_dijkstra_solver dijkstra(graph);
    std::vector<double> d;
    for (std::size_t i = begin; i < end; ++i) {
      dijkstra(source(i), d);
      visit(i, d);
    }
  };
#ifndef CGAL_LINKED_WITH_TBB
  static_assert(!std::is_convertible<ConcurrencyTag, CGAL::Parallel_tag>::value,
                "Parallel_tag is enabled but TBB is unavailable.");
  (void)grain;
  (void)threads;
  run(0, count);
#else
  if (std::is_convertible<ConcurrencyTag, CGAL::Parallel_tag>::value && threads != 1) {
    // At most `threads` threads, as for the other distances (for_each_base_vertex()).
    tbb::task_arena arena(threads == 0 ? tbb::task_arena::automatic : static_cast<int>(threads));
    arena.execute([&] {
      tbb::parallel_for(tbb::blocked_range<std::size_t>(0, count, grain),
                        [&](const tbb::blocked_range<std::size_t>& r) { run(r.begin(), r.end()); });
    });
  } else {
    run(0, count);
  }
#endif
}

} // namespace internal
} // namespace Topological_signatures_3
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIGNATURES_3_SHAPE_MATCHING_INTERNAL_FOR_EACH_DIJKSTRA_RUN_H
