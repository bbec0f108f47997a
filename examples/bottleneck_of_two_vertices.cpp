// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

// Compares two vertices of a mesh: the exact bottleneck distance of their
// persistence diagrams, an optimal matching of the points, and the distance of
// their signatures, which Theorem 3.2 of the paper bounds by twice the former.
//
// usage: bottleneck_of_two_vertices [MESH [I J]]

#include <CGAL/Topological_signatures_3.h>

#include "example_mesh.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <iterator>
#include <vector>

namespace TS = CGAL::Topological_signatures_3;

int main(int argc, char** argv)
{
  Mesh mesh;
  if (!read_example_mesh(argc, argv, mesh)) return 1;
  const std::size_t i = argc > 3 ? std::strtoul(argv[2], nullptr, 10) : 0;
  const std::size_t j = argc > 3 ? std::strtoul(argv[3], nullptr, 10) : mesh.number_of_vertices() / 2;
  if (i >= mesh.number_of_vertices() || j >= mesh.number_of_vertices()) {
    std::cerr << "the mesh has " << mesh.number_of_vertices() << " vertices\n";
    return 1;
  }
  const Mesh::Vertex_index x(static_cast<Mesh::size_type>(i)), y(static_cast<Mesh::size_type>(j));

  // Raw distances throughout (no log scaling), so that the diagrams and the
  // vectors are on the same scale and the bound can be checked as it is stated.
  const TS::Persistence_diagram dx = TS::vertex_persistence_diagram(mesh, x);
  const TS::Persistence_diagram dy = TS::vertex_persistence_diagram(mesh, y);
  const TS::Bottleneck_matching matching = TS::bottleneck_matching(dx, dy);
  std::cout << "vertex " << i << ": " << dx.size() << " points, vertex " << j << ": " << dy.size() << " points\n"
            << "bottleneck distance: " << matching.distance << '\n';

  // The pairs of the matching that cost the most, the one reaching the distance first.
  auto cost = [&](const std::pair<std::size_t, std::size_t>& pair) {
    const bool on_x = pair.first != TS::Bottleneck_matching::no_point,
               on_y = pair.second != TS::Bottleneck_matching::no_point;
    if (!on_y) return (dx[pair.first].death - dx[pair.first].birth) / 2;
    if (!on_x) return (dy[pair.second].death - dy[pair.second].birth) / 2;
    const TS::Persistence_point &p = dx[pair.first], &q = dy[pair.second];
    if (p.is_essential()) return std::abs(p.birth - q.birth);
    return std::max(std::abs(p.birth - q.birth), std::abs(p.death - q.death));
  };
  std::vector<std::pair<std::size_t, std::size_t> > pairs = matching.pairs;
  std::sort(pairs.begin(), pairs.end(), [&](const auto& a, const auto& b) { return cost(a) > cost(b); });
  for (std::size_t k = 0; k < std::min<std::size_t>(3, pairs.size()); ++k) {
    const auto& pair = pairs[k];
    std::cout << "  ";
    if (pair.first == TS::Bottleneck_matching::no_point) std::cout << "diagonal";
    else std::cout << '(' << dx[pair.first].birth << ", " << dx[pair.first].death << ')';
    std::cout << " -> ";
    if (pair.second == TS::Bottleneck_matching::no_point) std::cout << "diagonal";
    else std::cout << '(' << dy[pair.second].birth << ", " << dy[pair.second].death << ')';
    std::cout << ", cost " << cost(pair) << '\n';
  }

  std::vector<double> sx, sy;
  const auto np = TS::parameters::signature_dimension(10).use_log_scaling(false);
  TS::signature_vector(dx, std::back_inserter(sx), np);
  TS::signature_vector(dy, std::back_inserter(sy), np);
  double gap = 0;
  for (std::size_t k = 0; k < sx.size(); ++k) gap = std::max(gap, std::abs(sx[k] - sy[k]));
  std::cout << "signature distance |X - Y|_inf: " << gap << " <= 2 x bottleneck = " << 2 * matching.distance
            << (gap <= 2 * matching.distance ? " (Theorem 3.2 holds)" : " (VIOLATED)") << '\n';
  return gap <= 2 * matching.distance ? 0 : 2;
}
