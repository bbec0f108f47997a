// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef TOPOSIG_FNV1A_H
#define TOPOSIG_FNV1A_H

#include <cstdint>
#include <string>

namespace toposig {

/// The 64-bit FNV-1a hash of a byte string: the key of the feature cache's file
/// names and the checksum of a model's payload (not a cryptographic hash: it
/// catches corruption, not tampering).
inline std::uint64_t fnv1a(const std::string& bytes)
{
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

} // namespace toposig

#endif // TOPOSIG_FNV1A_H
