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
/// filtration of a vertex function `f` on a graph (paper's Algorithm 1, SPEC
/// section 2, with the package's total order and elder rule), in the convention
/// of the geodesic balls.  This is the sweep that `vertex_persistence_diagram()`
/// runs on `f_x`, offered for any function.
///
/// The vertices with a finite value are ordered by decreasing value, ties by
/// increasing vertex index (a strict total order).  A vertex with no earlier
/// neighbour starts a component, whose peak it is; a vertex touching several
/// components merges them into the one of earliest peak (elder rule), and every
/// other component, of peak `p`, dies there (saddle `s`), giving the point
/// `(f(s), f(p))`; neighbours of equal value count as earlier or later according
/// to the order.  Points of zero persistence are dropped.  Each connected
/// component of the graph induced by the finite-valued vertices gives one
/// essential point `(max f, +infinity)`, without saddle.
///
/// \tparam Graph a model of `VertexListGraph` and `IncidenceGraph` (any
///         Boost.Graph graph or CGAL graph-traits model; an undirected graph, or
///         a directed one listing each edge both ways).  No points are needed.
/// \tparam VertexValueMap a model of `ReadablePropertyMap` with
///         `boost::graph_traits<Graph>::%vertex_descriptor` as key type and a
///         number type (converted to `double`) as value type.
/// \tparam OutputIterator an output iterator accepting `Persistence_point`.
/// \tparam NamedParameters a sequence of named parameters.
///
/// \param g the graph.
/// \param f the function.  A vertex whose value is `+infinity` or `-infinity`
///        is not part of the filtration (this is how unreachable vertices are
///        left out).
/// \param out where the points go: the finite ones in the order in which their
///        component dies, then the essential ones in the order of their peaks.
/// \param np an optional sequence of named parameters among the ones listed below.
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{vertex_index_map}
///     \cgalParamDescription{a property map associating to each vertex of `g` a unique index between `0` and
///                           `num_vertices(g) - 1`: the saddle and peak of each point are reported as such
///                           indices, and ties are broken by them}
///     \cgalParamType{a class model of `ReadablePropertyMap` with `boost::graph_traits<Graph>::%vertex_descriptor`
///                    as key type and an integer type as value type}
///     \cgalParamDefault{`get(boost::vertex_index, g)`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// \returns `out` past the last point written.
/// \throws std::invalid_argument if a value is NaN (the message names the vertex
///         index), if an index is not in `[0, num_vertices(g))`, or if two
///         vertices have the same index.
///
/// Complexity: O(n log n) for the sort, then the union-find sweep (path
/// halving) over the out-edges of each vertex, O((n + E) log n) at worst,
/// near-linear in practice.  Memory: O(n).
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
