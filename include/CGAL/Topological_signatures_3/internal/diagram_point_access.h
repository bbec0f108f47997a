// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_TOPOLOGICAL_SIGNATURES_3_INTERNAL_DIAGRAM_POINT_ACCESS_H
#define CGAL_TOPOLOGICAL_SIGNATURES_3_INTERNAL_DIAGRAM_POINT_ACCESS_H

#include <CGAL/Topological_signatures_3/Persistence_diagram.h>

#include <utility>

namespace CGAL {
namespace Topological_signatures_3 {
namespace internal {

// The functions that read a diagram accept ranges of `Persistence_point` or of
// `std::pair<T, T>` (birth, death); these two accessors are the only place that
// knows both forms.
inline double birth_of(const Persistence_point& p) { return p.birth; }
inline double death_of(const Persistence_point& p) { return p.death; }
template <typename T> double birth_of(const std::pair<T, T>& p) { return static_cast<double>(p.first); }
template <typename T> double death_of(const std::pair<T, T>& p) { return static_cast<double>(p.second); }

} // namespace internal
} // namespace Topological_signatures_3
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIGNATURES_3_INTERNAL_DIAGRAM_POINT_ACCESS_H
