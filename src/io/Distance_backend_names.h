// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef TOPOSIG_DISTANCE_BACKEND_NAMES_H
#define TOPOSIG_DISTANCE_BACKEND_NAMES_H

// The distance backends by the names of the tool's --distance option.

#include <CGAL/Topological_signatures_3/distance_backends.h>

#include <string>

namespace toposig {

/// Calls `f` with the backend named `name` ("exact", "heat", "boost-dijkstra",
/// and "dijkstra" for any other name: the options' checks come first) and
/// returns what it returns.
template <typename F>
decltype(auto) with_distance_backend(const std::string& name, F&& f)
{
  namespace TS = CGAL::Topological_signatures_3;
  if (name == "exact") return f(TS::Exact_geodesic_distance());
  if (name == "heat") return f(TS::Heat_method_distance<>());
  if (name == "boost-dijkstra") return f(TS::Boost_dijkstra_distance());
  return f(TS::Dijkstra_distance());
}

} // namespace toposig

#endif // TOPOSIG_DISTANCE_BACKEND_NAMES_H
