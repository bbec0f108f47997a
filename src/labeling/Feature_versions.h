// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef TOPOSIG_FEATURE_VERSIONS_H
#define TOPOSIG_FEATURE_VERSIONS_H

// The versions of the definitions of the per-face features: the cache keys
// its files by them, and a model records those of the features it uses, so
// that neither serves features computed otherwise.  Bump one when its
// feature's definition changes.

#include "Face_features.h"

#include <string>

namespace toposig {

constexpr const char* classical_version = "classical-v2"; // v2: agd per component
constexpr const char* signature_version = "vertex-signatures-v1:dijkstra:ecc:nolog:21";
// v2: vertices on no non-degenerate triangle left out of the eigenproblem
constexpr const char* hks_version = "hks-v2:unit-area:k100:t8";

/// The versions of the features that `o` asks for, comma-separated ("none" for none).
inline std::string feature_definitions(const Feature_options& o)
{
  std::string s;
  auto add = [&](const char* version) { s += (s.empty() ? "" : ",") + std::string(version); };
  if (o.with_classical) add(classical_version);
  if (o.with_signature) add(signature_version);
  if (o.with_hks) add(hks_version);
  return s.empty() ? "none" : s;
}

} // namespace toposig

#endif // TOPOSIG_FEATURE_VERSIONS_H
