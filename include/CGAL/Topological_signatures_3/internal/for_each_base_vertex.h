// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_TOPOLOGICAL_SIGNATURES_3_INTERNAL_FOR_EACH_BASE_VERTEX_H
#define CGAL_TOPOLOGICAL_SIGNATURES_3_INTERNAL_FOR_EACH_BASE_VERTEX_H

#include <CGAL/Topological_signatures_3/internal/Base_vertex_pipeline.h>
#include <CGAL/Topological_signatures_3/internal/base_vertex_groups.h>
#include <CGAL/Topological_signatures_3/parameters.h>

#include <CGAL/boost/graph/iterator.h>
#include <CGAL/tags.h>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>
#endif

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <memory>
#include <mutex>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Topological_signatures_3 {
namespace internal {

/// The base vertices chosen by the `base_vertices` named parameter, all vertices by default.
template <typename Graph, typename NamedParameters>
std::vector<typename boost::graph_traits<Graph>::vertex_descriptor> base_vertex_list(const Graph& g,
                                                                                     const NamedParameters& np)
{
  std::vector<typename boost::graph_traits<Graph>::vertex_descriptor> list;
  if constexpr (parameters::is_default_parameter<NamedParameters, internal_np::base_vertices_t>::value) {
    for (auto v : make_range(vertices(g))) list.push_back(v);
  } else {
    for (auto v : parameters::get_parameter_reference(np, internal_np::base_vertices)) list.push_back(v);
  }
  return list;
}

/// Calls `body(pipeline, k, v)` for the k-th base vertex `v`, with a pipeline of
/// the calling thread.  The base vertices go in groups of nearby ones (one
/// `Base_vertex_pipeline::prepare()` per group, see `group_base_vertices()`;
/// groups of one, in order, when the backend does not batch).
/// `ConcurrencyTag`: `CGAL::Sequential_tag` runs the groups in order;
/// `CGAL::Parallel_tag` spreads them over TBB threads (at most the
/// `number_of_threads` named parameter, 0 for all), each with a pipeline of its
/// own made from a first one (sharing the compact adjacency and the read-only
/// parts of the distance solver).  Each base vertex's results are those of a
/// single run by deterministic code, so they do not depend on the groups or on
/// the number of threads.
/// The `progress_callback` named parameter, if given, is called as
/// `callback(done, total)` after each group, never from two threads at once;
/// when it returns `false`, no group starts any more and the function returns
/// `false` once the groups under way are finished.  Returns `true` when every
/// base vertex was done.
template <typename ConcurrencyTag, typename Graph, typename NamedParameters, typename Body>
bool for_each_base_vertex(const Graph& g, const NamedParameters& np, Body body)
{
  typedef Base_vertex_pipeline<Graph, NamedParameters> Pipeline;
  const auto base = base_vertex_list(g, np);
  Pipeline first(g, np);
  std::vector<std::size_t> index(base.size());
  for (std::size_t k = 0; k < base.size(); ++k)
    index[k] = first.index_of(base[k]); // refuses a bad base vertex before any work
  const Base_vertex_groups groups = group_base_vertices(*first.compact_graph(), index, Pipeline::batch_size);
  // The callback's state: the count of base vertices done and whether it asked
  // to stop.  A group costs one shortest-path tree a lane, so one lock a group
  // is nothing beside it.
  constexpr bool has_callback =
      !parameters::is_default_parameter<NamedParameters, internal_np::progress_callback_t>::value;
  [[maybe_unused]] auto callback = parameters::get_parameter(np, internal_np::progress_callback);
  std::mutex callback_mutex;
  std::size_t done = 0;
  std::atomic<bool> stopped(false);
  auto run_group = [&](Pipeline& pipeline, std::size_t i) {
    if (stopped.load(std::memory_order_relaxed)) return;
    const std::size_t begin = groups.offsets[i], count = groups.offsets[i + 1] - begin;
    std::size_t sources[Pipeline::batch_size];
    for (std::size_t j = 0; j < count; ++j) sources[j] = index[groups.positions[begin + j]];
    pipeline.prepare(sources, count);
    for (std::size_t j = 0; j < count; ++j) {
      const std::size_t k = groups.positions[begin + j];
      body(pipeline, k, base[k]);
    }
    if constexpr (has_callback) {
      std::lock_guard<std::mutex> lock(callback_mutex);
      done += count;
      if (!stopped.load(std::memory_order_relaxed) && !callback(done, base.size()))
        stopped.store(true, std::memory_order_relaxed);
    }
  };

#ifndef CGAL_LINKED_WITH_TBB
  static_assert(!std::is_convertible<ConcurrencyTag, CGAL::Parallel_tag>::value,
                "Parallel_tag is enabled but TBB is unavailable.");
#else
  const std::size_t threads =
      parameters::choose_parameter(parameters::get_parameter(np, internal_np::number_of_threads), std::size_t(0));
  if (std::is_convertible<ConcurrencyTag, CGAL::Parallel_tag>::value && threads != 1 && groups.size() > 1) {
    tbb::enumerable_thread_specific<std::unique_ptr<Pipeline> > pipelines;
    tbb::task_arena arena(threads == 0 ? tbb::task_arena::automatic : static_cast<int>(threads));
    const std::size_t grain = std::max<std::size_t>(1, 16 / Pipeline::batch_size);
    arena.execute([&] {
      tbb::parallel_for(tbb::blocked_range<std::size_t>(0, groups.size(), grain),
                        [&](const tbb::blocked_range<std::size_t>& r) {
                          std::unique_ptr<Pipeline>& local = pipelines.local();
                          if (!local) local.reset(new Pipeline(first, g, np));
                          for (std::size_t i = r.begin(); i != r.end(); ++i) run_group(*local, i);
                        });
    });
    return !stopped.load();
  }
#endif
  for (std::size_t i = 0; i < groups.size() && !stopped.load(std::memory_order_relaxed); ++i) run_group(first, i);
  return !stopped.load();
}

} // namespace internal
} // namespace Topological_signatures_3
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIGNATURES_3_INTERNAL_FOR_EACH_BASE_VERTEX_H
