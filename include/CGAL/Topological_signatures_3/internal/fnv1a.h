// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_TOPOLOGICAL_SIGNATURES_3_INTERNAL_FNV1A_H
#define CGAL_TOPOLOGICAL_SIGNATURES_3_INTERNAL_FNV1A_H

#include <cstdint>
#include <string>

namespace CGAL {
namespace Topological_signatures_3 {
namespace internal {

// A 64-bit FNV-1a hash of a byte string: the checksum of a model's payload and
// the key of the tool's feature cache (it catches corruption, not tampering).
// The offset basis is the one the files have always used, one digit short of
// FNV's published 14695981039346656037: changing it would void their checksums.
inline std::uint64_t fnv1a(const std::string& bytes)
{
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

/// The hash as 16 lowercase hexadecimal digits, as files write it.
inline std::string fnv1a_hex(const std::string& bytes)
{
  static const char digits[] = "0123456789abcdef";
  std::uint64_t x = fnv1a(bytes);
  std::string s(16, '0');
  for (int i = 15; i >= 0; --i, x >>= 4) s[i] = digits[x & 15];
  return s;
}

} // namespace internal
} // namespace Topological_signatures_3
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIGNATURES_3_INTERNAL_FNV1A_H
