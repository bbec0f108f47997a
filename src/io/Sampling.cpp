// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#include "Sampling.h"

#include "Distance_backend_names.h"

#include <CGAL/Topological_signatures_3.h>
#include <CGAL/Topological_signatures_3/internal/splitmix64.h>

#include <cstdint>
#include <limits>

namespace toposig {

namespace TS = CGAL::Topological_signatures_3;

namespace {

// SplitMix64's first draw: the same first vertex for a seed on every
// platform, unlike the standard distributions, whose algorithms are not specified.
std::uint64_t mix(std::uint64_t x) { return CGAL::Topological_signatures_3::internal::splitmix64(x); }

void distances_from(const Mesh& mesh, Mesh::Vertex_index source, std::vector<double>& d, const std::string& distance)
{
  auto map = boost::make_iterator_property_map(d.begin(), get(boost::vertex_index, mesh));
  with_distance_backend(distance, [&](auto backend) {
    TS::geodesic_distances(mesh, source, map, TS::parameters::distance_backend(backend));
  });
}

} // namespace

std::vector<std::size_t> farthest_point_sample(const Mesh& mesh, std::size_t k, unsigned long long seed,
                                               const std::string& distance)
{
  const std::size_t n = mesh.number_of_vertices();
  std::vector<std::size_t> chosen;
  if (k == 0 || n == 0) return chosen;
  std::vector<double> nearest(n, std::numeric_limits<double>::infinity()), d(n);
  std::vector<bool> taken(n, false);
  std::size_t next = static_cast<std::size_t>(mix(seed) % n);
  while (true) {
    chosen.push_back(next);
    taken[next] = true;
    if (chosen.size() == k) break;
    distances_from(mesh, Mesh::Vertex_index(static_cast<Mesh::size_type>(next)), d, distance);
    // The strict comparison keeps the smallest index among ties; a vertex
    // already taken is skipped even when duplicates give others distance 0.
    bool found = false;
    for (std::size_t v = 0; v < n; ++v) {
      if (d[v] < nearest[v]) nearest[v] = d[v];
      if (!taken[v] && (!found || nearest[v] > nearest[next])) {
        next = v;
        found = true;
      }
    }
  }
  return chosen;
}

} // namespace toposig
