// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_TOPOLOGICAL_SIGNATURES_3_INTERNAL_FOR_EACH_BASE_VERTEX_H
#define CGAL_TOPOLOGICAL_SIGNATURES_3_INTERNAL_FOR_EACH_BASE_VERTEX_H

#include <CGAL/Topological_signatures_3/internal/Base_vertex_pipeline.h>
#include <CGAL/Topological_signatures_3/parameters.h>

#include <CGAL/boost/graph/iterator.h>
#include <CGAL/tags.h>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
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
/// the calling thread.  `ConcurrencyTag`: `CGAL::Sequential_tag` runs in order;
/// `CGAL::Parallel_tag` spreads the base vertices over TBB threads (at most the
/// `number_of_threads` named parameter, 0 for all), each with a pipeline of its
/// own made from a first one (sharing the compact adjacency and the read-only
/// parts of the distance solver).  Each base vertex is computed alone by
/// deterministic code, so the results do not depend on the number of threads.
template <typename ConcurrencyTag, typename Graph, typename NamedParameters, typename Body>
void for_each_base_vertex(const Graph& g, const NamedParameters& np, Body body)
{
  typedef Base_vertex_pipeline<Graph, NamedParameters> Pipeline;
  const auto base = base_vertex_list(g, np);
  Pipeline first(g, np);
  for (auto v : base) first.index_of(v); // refuse a bad base vertex before any work

#ifndef CGAL_LINKED_WITH_TBB
  static_assert(!std::is_convertible<ConcurrencyTag, CGAL::Parallel_tag>::value,
                "Parallel_tag is enabled but TBB is unavailable.");
#else
  const std::size_t threads =
      parameters::choose_parameter(parameters::get_parameter(np, internal_np::number_of_threads), std::size_t(0));
  if (std::is_convertible<ConcurrencyTag, CGAL::Parallel_tag>::value && threads != 1 && base.size() > 1) {
    tbb::enumerable_thread_specific<std::unique_ptr<Pipeline> > pipelines;
    tbb::task_arena arena(threads == 0 ? tbb::task_arena::automatic : static_cast<int>(threads));
    arena.execute([&] {
      tbb::parallel_for(tbb::blocked_range<std::size_t>(0, base.size(), 16), [&](const tbb::blocked_range<std::size_t>& r) {
        std::unique_ptr<Pipeline>& local = pipelines.local();
        if (!local) local.reset(new Pipeline(first, g, np));
        for (std::size_t k = r.begin(); k != r.end(); ++k) body(*local, k, base[k]);
      });
    });
    return;
  }
#endif
  for (std::size_t k = 0; k < base.size(); ++k) body(first, k, base[k]);
}

} // namespace internal
} // namespace Topological_signatures_3
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIGNATURES_3_INTERNAL_FOR_EACH_BASE_VERTEX_H
