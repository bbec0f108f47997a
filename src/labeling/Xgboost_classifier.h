// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef TOPOSIG_XGBOOST_CLASSIFIER_H
#define TOPOSIG_XGBOOST_CLASSIFIER_H

// Gradient-boosted trees (XGBoost's C API, Debian libxgboost-dev) giving
// per-face label probabilities: trained from a feature matrix, kept as the
// library's own serialized model (UBJSON bytes) inside a toposig model file.

#include <cstddef>
#include <string>
#include <vector>

namespace toposig {

struct Xgboost_parameters
{
  int rounds = 60;          // boosting rounds (trees per label)
  int max_depth = 6;
  double learning_rate = 0.2;
  double subsample = 0.7;   // rows per tree
  double column_sample = 0.7;
  int threads = 0;          // 0: all cores
  int seed = 0;
  // A random forest instead of boosting (XGBoost's random-forest mode): each
  // round grows `forest_trees` trees per label, averaged, each on `subsample`
  // of the rows and `sqrt(columns)` columns per split; random_forest() sets
  // one round.
  int forest_trees = 0;
};

/// XGBoost's random-forest mode as `train --classifier forest` sets it: `trees`
/// trees per label of depth 12, each on 63 % of the rows (the fraction of
/// distinct rows in a bootstrap sample), one round at learning rate 1.
Xgboost_parameters random_forest(int trees);

/// Trains a multi-class model on `rows` x `columns` features (row-major) with
/// labels in [0, label_count); returns the serialized model.
std::string xgboost_train(const std::vector<float>& features, std::size_t columns, const std::vector<float>& labels,
                          std::size_t label_count, const Xgboost_parameters& parameters);

/// Per-row label probabilities (row-major, `label_count` per row) of a
/// serialized model.
std::vector<double> xgboost_predict(const std::string& model, const std::vector<float>& features, std::size_t columns,
                                    std::size_t label_count, int threads);

} // namespace toposig

#endif // TOPOSIG_XGBOOST_CLASSIFIER_H
