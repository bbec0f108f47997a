// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_TOPOLOGICAL_SIGNATURES_3_INTERNAL_SPLITMIX64_H
#define CGAL_TOPOLOGICAL_SIGNATURES_3_INTERNAL_SPLITMIX64_H

#include <cstdint>

namespace CGAL {
namespace Topological_signatures_3 {
namespace internal {

// One step of SplitMix64 (Steele, Lea, Flood 2014): advances `state` and
// returns the next draw.  The same numbers on every platform, which the
// standard library's distributions do not promise.
inline std::uint64_t splitmix64(std::uint64_t& state)
{
  std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

} // namespace internal
} // namespace Topological_signatures_3
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIGNATURES_3_INTERNAL_SPLITMIX64_H
