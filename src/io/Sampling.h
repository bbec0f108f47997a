// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef TOPOSIG_SAMPLING_H
#define TOPOSIG_SAMPLING_H

#include "Mesh_io.h"

#include <cstddef>
#include <string>
#include <vector>

namespace toposig {

/// `k` vertex indices by farthest-point sampling in the distance of backend
/// `distance` ("dijkstra", "exact", "heat" or "boost-dijkstra"): the first is
/// chosen by `seed`, each next one is the vertex farthest from those chosen
/// (another connected component counts as infinitely far; ties go to the
/// smallest index).  Deterministic given `seed`; `k` must be at most the number
/// of vertices.
std::vector<std::size_t> farthest_point_sample(const Mesh& mesh, std::size_t k, unsigned long long seed,
                                               const std::string& distance);

} // namespace toposig

#endif // TOPOSIG_SAMPLING_H
