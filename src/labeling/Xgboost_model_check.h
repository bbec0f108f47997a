// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef TOPOSIG_XGBOOST_MODEL_CHECK_H
#define TOPOSIG_XGBOOST_MODEL_CHECK_H

// XGBoost (1.7) trusts the model it loads: a string length beyond the end of
// the bytes makes its UBJSON reader copy out of bounds, a child index out of
// range or a cycle in a tree makes its predictor read out of bounds or loop
// for ever, a leaf value NaN gives NaN probabilities.  Model files of versions
// 1 and 2 have no checksum to keep such bytes from it, so every XGBoost
// payload is read here first, as the UBJSON specification (draft 12) reads
// it, and its trees are checked as the predictor walks them.

#include <cstddef>
#include <string>

namespace toposig {

/// Returns an empty string when `bytes` is one well-formed UBJSON document,
/// of the markers XGBoost reads (every length and count within the bytes
/// left, typed arrays of numbers only, containers closed, nesting at most 64
/// deep, nothing after it), holding a gbtree model of objective
/// multi:softprob whose `num_feature` and `num_class` are those of the model
/// file (`feature_count`, `label_count`, which `label` checks against what it
/// computes), whose tree ids fill their places and `tree_info` output groups
/// are below `num_class`, and whose trees XGBoost can load and walk: per tree,
/// arrays of `num_nodes` values, every node reached once from the root and
/// from the parent it names, children in range, split features below
/// `num_feature`, numerical splits only, finite values.  Otherwise returns
/// what is wrong: "is not well-formed UBJSON: ... at byte N" or "is not a
/// model XGBoost can use: ...".
std::string xgboost_model_problem(const std::string& bytes, std::size_t feature_count, std::size_t label_count);

} // namespace toposig

#endif // TOPOSIG_XGBOOST_MODEL_CHECK_H
