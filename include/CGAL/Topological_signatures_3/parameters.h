// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_TOPOLOGICAL_SIGNATURES_3_PARAMETERS_H
#define CGAL_TOPOLOGICAL_SIGNATURES_3_PARAMETERS_H

/// \file parameters.h
/// Named parameters of the package.  CGAL's list of named parameters is closed
/// (its chaining member functions are generated from a fixed list), so the
/// package defines its own `Named_function_parameters`, derived from CGAL's: it
/// chains CGAL's parameters and the package's alike, and it is accepted by every
/// CGAL function that takes named parameters.

#include <CGAL/Named_function_parameters.h>

namespace CGAL {
namespace Topological_signatures_3 {

#ifndef DOXYGEN_RUNNING // the generated chain members: documented in the user manual
namespace internal_np {
#define CGAL_add_named_parameter(X, Y, Z) enum X { Y };
#include <CGAL/Topological_signatures_3/internal/parameters_interface.h>
#undef CGAL_add_named_parameter
} // namespace internal_np

template <typename T, typename Tag, typename Base = CGAL::internal_np::No_property>
struct Named_function_parameters : CGAL::Named_function_parameters<T, Tag, Base>
{
  typedef CGAL::Named_function_parameters<T, Tag, Base> Cgal_parameters;
  typedef Named_function_parameters<T, Tag, Base> self;

  Named_function_parameters() : Cgal_parameters() {}
  Named_function_parameters(const T& v) : Cgal_parameters(v) {}
  Named_function_parameters(const T& v, const Base& b) : Cgal_parameters(v, b) {}

#define CGAL_add_named_parameter(X, Y, Z)                                     \
  template <typename K>                                                       \
  Named_function_parameters<K, CGAL::internal_np::X, self> Z(const K& k) const \
  {                                                                           \
    return Named_function_parameters<K, CGAL::internal_np::X, self>(k, *this); \
  }
#include <CGAL/STL_Extension/internal/parameters_interface.h>
#undef CGAL_add_named_parameter

#define CGAL_add_named_parameter(X, Y, Z)                                     \
  template <typename K>                                                       \
  Named_function_parameters<K, internal_np::X, self> Z(const K& k) const      \
  {                                                                           \
    return Named_function_parameters<K, internal_np::X, self>(k, *this);      \
  }
#include <CGAL/Topological_signatures_3/internal/parameters_interface.h>
#undef CGAL_add_named_parameter
};
#endif

/// The free functions that start a chain of named parameters: CGAL's own names
/// (`vertex_point_map`, `vertex_index_map`, ...) and the package's.
namespace parameters {

typedef Named_function_parameters<bool, CGAL::internal_np::all_default_t> Default_named_parameters;

inline Default_named_parameters default_values() { return Default_named_parameters(); }

#ifndef DOXYGEN_RUNNING
#define CGAL_add_named_parameter(X, Y, Z)                                     \
  template <typename K>                                                       \
  Named_function_parameters<K, CGAL::internal_np::X> Z(const K& k)            \
  {                                                                           \
    return Named_function_parameters<K, CGAL::internal_np::X>(k);             \
  }
#include <CGAL/STL_Extension/internal/parameters_interface.h>
#undef CGAL_add_named_parameter

#define CGAL_add_named_parameter(X, Y, Z)                                     \
  template <typename K>                                                       \
  Named_function_parameters<K, internal_np::X> Z(const K& k)                  \
  {                                                                           \
    return Named_function_parameters<K, internal_np::X>(k);                   \
  }
#include <CGAL/Topological_signatures_3/internal/parameters_interface.h>
#undef CGAL_add_named_parameter
#endif

using CGAL::parameters::choose_parameter;
using CGAL::parameters::get_parameter;
using CGAL::parameters::get_parameter_reference;
using CGAL::parameters::is_default_parameter;

} // namespace parameters
} // namespace Topological_signatures_3
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIGNATURES_3_PARAMETERS_H
