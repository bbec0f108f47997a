// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_TOPOLOGICAL_SIGNATURES_3_SUPERLEVEL_PERSISTENCE_H
#define CGAL_TOPOLOGICAL_SIGNATURES_3_SUPERLEVEL_PERSISTENCE_H

#include <CGAL/Topological_signatures_3/Persistence_diagram.h>
#include <CGAL/Topological_signatures_3/internal/Superlevel_persistence_engine.h>
#include <CGAL/Topological_signatures_3/parameters.h>

#include <CGAL/Iterator_range.h>

#include <boost/graph/graph_traits.hpp>
#include <boost/graph/properties.hpp>
#include <boost/property_map/property_map.hpp>

#include <cmath>
#include <cstddef>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {
namespace Topological_signatures_3 {

/// \ingroup PkgTopologicalSignatures3Ref
/// Computes the 0-dimensional persistence diagram of the superlevel-set
/// filtration of a vertex function on a graph (paper's Algorithm 1, SPEC
/// section 2), in the convention of the geodesic balls: a component with peak
/// `p` that dies at saddle `s` gives the point `(f(s), f(p))`; points of zero
/// persistence are dropped; each connected component gives one essential point
/// `(max f, +infinity)`.
///
/// \tparam Graph a model of `VertexListGraph` and `IncidenceGraph` (any
///         Boost.Graph graph or CGAL graph-traits model; an undirected graph, or
///         a directed one listing each edge both ways).
/// \tparam VertexValueMap a `ReadablePropertyMap` from vertices to a number.
/// \tparam OutputIterator an output iterator accepting `Persistence_point`.
///
/// \param g the graph.
/// \param f the function.  A vertex whose value is `+infinity` or `-infinity`
///        is not part of the filtration (this is how unreachable vertices are
///        left out); a NaN value throws `std::invalid_argument`.
/// \param out where the points go: the finite ones in the order in which their
///        component dies, then the essential ones.
/// \param np optional named parameters: `vertex_index_map` (default
///        `get(boost::vertex_index, g)`), a map to `0..num_vertices(g)-1`; the
///        saddle and peak of each point are reported as such indices.
template <typename Graph, typename VertexValueMap, typename OutputIterator,
          typename CGAL_NP_TEMPLATE_PARAMETERS>
OutputIterator superlevel_persistence_diagram(const Graph& g, VertexValueMap f, OutputIterator out,
                                              const CGAL_NP_CLASS& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  typedef boost::graph_traits<Graph> Traits;
  typedef typename Traits::vertex_descriptor vertex_descriptor;

  auto vim = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_index),
                              get(boost::vertex_index, g));

  const std::size_t n = static_cast<std::size_t>(num_vertices(g));
  std::vector<vertex_descriptor> vertex_of(n);
  std::vector<double> values(n);
  std::vector<bool> seen(n, false);
  std::vector<std::size_t> order;
  order.reserve(n);
  for (vertex_descriptor v : make_range(vertices(g))) {
    const std::size_t i = static_cast<std::size_t>(get(vim, v));
    if (i >= n)
      throw std::invalid_argument("superlevel_persistence_diagram: the vertex index map gives an index "
                                  "out of 0..num_vertices-1");
    if (seen[i])
      throw std::invalid_argument("superlevel_persistence_diagram: the vertex index map gives index " +
                                  std::to_string(i) + " to two vertices");
    seen[i] = true;
    vertex_of[i] = v;
    const double value = static_cast<double>(get(f, v));
    if (std::isnan(value)) {
      std::ostringstream message;
      message << "superlevel_persistence_diagram: the function is NaN at vertex " << i;
      throw std::invalid_argument(message.str());
    }
    values[i] = value;
    if (std::isfinite(value)) order.push_back(i);
  }
  internal::sort_superlevel_order(order, values);

  internal::Superlevel_persistence_engine engine;
  return engine.run(order, values, n,
                    [&](std::size_t i, auto&& visit) {
                      for (auto e : make_range(out_edges(vertex_of[i], g)))
                        visit(static_cast<std::size_t>(get(vim, target(e, g))));
                    },
                    out);
}

} // namespace Topological_signatures_3
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIGNATURES_3_SUPERLEVEL_PERSISTENCE_H
