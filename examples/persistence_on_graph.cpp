// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

// The persistence part alone, on any Boost.Graph graph and any vertex function:
// here a path 0 - 1 - ... - 8 with two bumps, then the vector of its diagram.

#include <CGAL/Topological_signatures_3/signature_vector.h>
#include <CGAL/Topological_signatures_3/superlevel_persistence.h>

#include <boost/graph/adjacency_list.hpp>

#include <iostream>
#include <iterator>
#include <vector>

namespace TS = CGAL::Topological_signatures_3;
typedef boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS> Graph;

int main()
{
  const std::vector<double> f = {0, 2, 5, 3, 1, 2, 4, 2, 0};
  Graph g(f.size());
  for (std::size_t i = 0; i + 1 < f.size(); ++i) add_edge(i, i + 1, g);

  TS::Persistence_diagram diagram;
  TS::superlevel_persistence_diagram(g, boost::make_iterator_property_map(f.begin(), get(boost::vertex_index, g)),
                                     std::back_inserter(diagram));
  // The bump of height 4 dies at the valley of height 1: the point (1, 4);
  // the highest bump gives the essential point (5, inf).
  for (const TS::Persistence_point& p : diagram)
    std::cout << "(" << p.birth << ", " << p.death << ")\n";

  std::vector<double> signature;
  TS::signature_vector(diagram, std::back_inserter(signature),
                       TS::parameters::signature_dimension(3).use_log_scaling(false));
  std::cout << "signature:";
  for (double s : signature) std::cout << ' ' << s; // 1.5 0 0
  std::cout << '\n';
  return 0;
}
