// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_TOPOLOGICAL_SIGNATURES_3_SHAPE_MATCHING_MAP_EVALUATION_H
#define CGAL_TOPOLOGICAL_SIGNATURES_3_SHAPE_MATCHING_MAP_EVALUATION_H

#include <CGAL/Topological_signatures_3/Shape_matching/Laplace_beltrami_basis.h>
#include <CGAL/Topological_signatures_3/Shape_matching/functional_map.h>
#include <CGAL/Topological_signatures_3/Shape_matching/internal/for_each_dijkstra_run.h>
#include <CGAL/Topological_signatures_3/Shape_matching/internal/unfolded_edge_graph.h>
#include <CGAL/Topological_signatures_3/internal/for_each_base_vertex.h>
#include <CGAL/Topological_signatures_3/parameters.h>

#include <CGAL/tags.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <utility>
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {
namespace Topological_signatures_3 {

/// \ingroup PkgTopologicalSignatures3Matching
/// The errors of one map at the ground-truth points, in units of `sqrt(area)`
/// of the target.
struct Map_errors
{
  std::vector<double> strict;         ///< distance from the image to the true image
  std::vector<double> symmetry_aware; ///< the smaller of that and the distance to the symmetric true image
};

/// Selects the distance of `evaluate_maps()`: Dijkstra on the edges and on the
/// unfolded diagonals of pairs of adjacent triangles (the default, see
/// `evaluate_maps()`), or one of the package's backends through the
/// `distance_backend` named parameter.
struct Unfolded_dijkstra_distance
{};


/// \ingroup PkgTopologicalSignatures3Matching
/// The geodesic errors of point-to-point maps `S -> T` at ground-truth points
/// (Kim, Lipman, Funkhouser 2011): point `k` is source vertex `source_points[k]`,
/// whose true image is `target_points[k]`, and `symmetric_points[k]` under the
/// left-right symmetry of the target (empty: the symmetry-aware errors are the
/// strict ones).  The error is the distance on the target from the computed image
/// to the true one, divided by `sqrt(area(T))`.  Distances: one single-source
/// run from each distinct true image, of Dijkstra on the edges and the unfolded
/// diagonals of the target by default (nearer the exact geodesics than the edges
/// alone, at a fraction of their cost: see matching.md), or of the package's backend given by the named
/// parameter `distance_backend`.  Several maps are evaluated with the same runs.
///
/// \tparam ConcurrencyTag `CGAL::Sequential_tag` (default), or `CGAL::Parallel_tag`
///         (needs TBB) for the runs on all cores; the result does not depend on it.
/// \tparam TriangleMesh a model of `FaceListGraph` whose faces are triangles.
/// \tparam NamedParameters a sequence of named parameters.
///
/// \param target the target mesh.
/// \param maps point-to-point maps by vertex indices (see `Point_to_point_map`):
///        entry `x` of a map is the target index of the image of source vertex `x`.
/// \param source_points, target_points, symmetric_points vertex indices on the
///        source and on the target (in `vertex_index_map`), the same number of each.
/// \param np an optional sequence of named parameters among the ones listed below.
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{distance_backend}
///     \cgalParamDescription{the distances on the target, as for `geodesic_distances()`}
///     \cgalParamType{`Dijkstra_distance`, `Boost_dijkstra_distance`, `Exact_geodesic_distance` or
///                    `Heat_method_distance<Mode>`}
///     \cgalParamDefault{Dijkstra on the edges and the unfolded diagonals, described above}
///   \cgalParamNEnd
///   \cgalParamNBegin{number_of_threads}
///     \cgalParamDescription{the largest number of threads, with `CGAL::Parallel_tag`}
///     \cgalParamType{an integer}
///     \cgalParamDefault{0 (all cores)}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{a property map associating points to the vertices of `target`}
///     \cgalParamType{a class model of `ReadablePropertyMap` with `boost::graph_traits<TriangleMesh>::%vertex_descriptor`
///                    as key type and `%Point_3` as value type}
///     \cgalParamDefault{`boost::get(CGAL::vertex_point, target)`}
///     \cgalParamExtra{If this parameter is omitted, an internal property map for `CGAL::vertex_point_t`
///                     must be available in `TriangleMesh`.}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_index_map}
///     \cgalParamDescription{a property map associating to each vertex of `target` a unique index between `0` and
///                           `num_vertices(target) - 1`: the indices of the maps and of the ground truth}
///     \cgalParamType{a class model of `ReadablePropertyMap` with `boost::graph_traits<TriangleMesh>::%vertex_descriptor`
///                    as key type and `std::size_t` as value type}
///     \cgalParamDefault{an automatically indexed internal map}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// \return one `Map_errors` per map, in the order of `maps`; an image on another
///         component of the target than its true image has an infinite error.
/// \throws std::invalid_argument when the ground-truth lists differ in size or
///         a vertex index is out of range of the maps or of the target.
template <typename ConcurrencyTag = CGAL::Sequential_tag, typename TriangleMesh,
          typename NamedParameters = parameters::Default_named_parameters>
std::vector<Map_errors> evaluate_maps(const TriangleMesh& target, const std::vector<Point_to_point_map>& maps,
                                      const std::vector<std::size_t>& source_points,
                                      const std::vector<std::size_t>& target_points,
                                      const std::vector<std::size_t>& symmetric_points,
                                      const NamedParameters& np = parameters::default_values())
{
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;
  const std::size_t n = static_cast<std::size_t>(num_vertices(target)), points = source_points.size();
  if (target_points.size() != points || (!symmetric_points.empty() && symmetric_points.size() != points))
    throw std::invalid_argument("the ground-truth files do not have the same number of points");
  for (std::size_t t : target_points)
    if (t >= n) throw std::invalid_argument("a ground-truth target vertex is out of range");
  for (std::size_t t : symmetric_points)
    if (t >= n) throw std::invalid_argument("a symmetric ground-truth vertex is out of range");
  for (const Point_to_point_map& map : maps) {
    for (std::size_t s : source_points)
      if (s >= map.size()) throw std::invalid_argument("a ground-truth source vertex is out of range of the map");
    for (std::size_t t : map)
      if (t >= n) throw std::invalid_argument("the map sends a vertex out of the target");
  }
  const double area = cotangent_laplacian(target, np).area;
  const double unit = std::sqrt(area);

  // Which points each source of distances serves: as the true image (slot 0) or
  // as the symmetric one (slot 1).
  std::vector<std::vector<std::pair<std::size_t, int>>> served(n);
  for (std::size_t k = 0; k < points; ++k) {
    served[target_points[k]].emplace_back(k, 0);
    if (!symmetric_points.empty()) served[symmetric_points[k]].emplace_back(k, 1);
  }
  std::vector<vertex_descriptor> sources;
  std::vector<vertex_descriptor> all(vertices(target).begin(), vertices(target).end());
  auto vim = CGAL::get_initialized_vertex_index_map(target, np);
  for (vertex_descriptor v : all)
    if (!served[static_cast<std::size_t>(get(vim, v))].empty()) sources.push_back(v);

  const double inf = std::numeric_limits<double>::infinity();
  std::vector<std::vector<double>> to_true(maps.size(), std::vector<double>(points, inf)), to_symmetric = to_true;
  // Each point is written by the one source that serves it in that slot: no race.
  auto record = [&](std::size_t s, const std::vector<double>& d) {
    for (const auto& [k, slot] : served[s])
      for (std::size_t m = 0; m < maps.size(); ++m)
        (slot == 0 ? to_true : to_symmetric)[m][k] = d[maps[m][source_points[k]]] / unit;
  };
  if constexpr (parameters::is_default_parameter<NamedParameters, internal_np::distance_backend_t>::value) {
    const std::size_t threads =
        parameters::choose_parameter(parameters::get_parameter(np, internal_np::number_of_threads), std::size_t(0));
    internal::for_each_dijkstra_run<ConcurrencyTag>(
        internal::unfolded_edge_graph(target, np), sources.size(), 16, threads,
        [&](std::size_t i) { return static_cast<std::size_t>(get(vim, sources[i])); },
        [&](std::size_t i, const std::vector<double>& d) { record(static_cast<std::size_t>(get(vim, sources[i])), d); });
  } else {
    auto np_sources = np.base_vertices(sources);
    typedef internal::Base_vertex_pipeline<TriangleMesh, decltype(np_sources)> Pipeline;
    internal::for_each_base_vertex<ConcurrencyTag>(
        target, np_sources, [&](Pipeline& pipeline, std::size_t, vertex_descriptor v) {
          const std::size_t s = pipeline.index_of(v);
          record(s, pipeline.distances(s));
        });
  }
  std::vector<Map_errors> result(maps.size());
  for (std::size_t m = 0; m < maps.size(); ++m) {
    result[m].strict = to_true[m];
    result[m].symmetry_aware = to_true[m];
    if (!symmetric_points.empty())
      for (std::size_t k = 0; k < points; ++k)
        result[m].symmetry_aware[k] = std::min(to_true[m][k], to_symmetric[m][k]);
  }
  return result;
}

/// \ingroup PkgTopologicalSignatures3Matching
/// The cumulative curve of errors: for each threshold `r` of `thresholds`, the
/// fraction of the errors that are at most `r`.
inline std::vector<double> cumulative_error_curve(const std::vector<double>& errors,
                                                  const std::vector<double>& thresholds)
{
  std::vector<double> sorted = errors;
  std::sort(sorted.begin(), sorted.end());
  std::vector<double> curve;
  for (double r : thresholds)
    curve.push_back(sorted.empty() ? 0.
                                   : double(std::upper_bound(sorted.begin(), sorted.end(), r) - sorted.begin()) /
                                         double(sorted.size()));
  return curve;
}

} // namespace Topological_signatures_3
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIGNATURES_3_SHAPE_MATCHING_MAP_EVALUATION_H
