// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_TOPOLOGICAL_SIGNATURES_3_SEGMENTATION_INTERNAL_XGBOOST_CLASSIFIER_H
#define CGAL_TOPOLOGICAL_SIGNATURES_3_SEGMENTATION_INTERNAL_XGBOOST_CLASSIFIER_H

// Random forests and gradient-boosted trees from XGBoost's C API (Debian
// libxgboost-dev; link CGAL::Topological_signatures_3_XGBoost_support): per-face
// label probabilities, the model kept as XGBoost's own serialized bytes (UBJSON).

#include <CGAL/Topological_signatures_3/Segmentation/Invalid_face_labeling_model.h>

#include <xgboost/c_api.h>

#include <cmath>
#include <cstddef>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {
namespace Topological_signatures_3 {
namespace internal {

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
  // of the rows and `sqrt(columns)` columns per split; xgboost_random_forest() sets
  // one round.
  int forest_trees = 0;
};

inline void check_xgboost(int status, const char* what)
{
  if (status == 0) return;
  // XGBoost's message ends with a stack trace of its own internals: not for users.
  // Some quote the whole model (megabytes of JSON): the first 300 characters say enough.
  std::string message = XGBGetLastError();
  message = message.substr(0, message.find("Stack trace:"));
  message.erase(message.find_last_not_of(" \n") + 1);
  if (message.size() > 300) message = message.substr(0, 300) + " [...]";
  throw std::runtime_error(std::string("XGBoost ") + what + ": " + message);
}

// Owns the C handles, so that an exception frees them.
struct Xgboost_matrix
{
  DMatrixHandle handle = nullptr;
  Xgboost_matrix(const std::vector<float>& features, std::size_t columns)
  {
    if (columns == 0 || features.size() % columns != 0) throw std::invalid_argument("feature matrix of a bad shape");
    check_xgboost(XGDMatrixCreateFromMat(features.data(), features.size() / columns, columns,
                                         std::numeric_limits<float>::quiet_NaN(), &handle),
                  "matrix");
  }
  ~Xgboost_matrix() { XGDMatrixFree(handle); }
};

struct Xgboost_booster
{
  BoosterHandle handle = nullptr;
  Xgboost_booster(const DMatrixHandle* cache, bst_ulong count)
  {
    check_xgboost(XGBoosterCreate(cache, count, &handle), "booster");
  }
  ~Xgboost_booster() { XGBoosterFree(handle); }
  void set(const char* name, const std::string& value)
  {
    check_xgboost(XGBoosterSetParam(handle, name, value.c_str()), name);
  }
};

inline std::string xgboost_train(const std::vector<float>& features, std::size_t columns,
                                 const std::vector<float>& labels, std::size_t label_count, const Xgboost_parameters& p)
{
  Xgboost_matrix train(features, columns);
  if (labels.size() != features.size() / columns) throw std::invalid_argument("one label per training row needed");
  check_xgboost(XGDMatrixSetFloatInfo(train.handle, "label", labels.data(), labels.size()), "labels");
  Xgboost_booster booster(&train.handle, 1);
  booster.set("objective", "multi:softprob");
  booster.set("num_class", std::to_string(label_count));
  booster.set("tree_method", "hist");
  booster.set("max_depth", std::to_string(p.max_depth));
  booster.set("eta", std::to_string(p.learning_rate));
  booster.set("subsample", std::to_string(p.subsample));
  if (p.forest_trees > 0) {
    // Columns drawn at each split, as random forests do: sqrt(columns) of them.
    booster.set("num_parallel_tree", std::to_string(p.forest_trees));
    booster.set("colsample_bynode", std::to_string(std::sqrt(double(columns)) / double(columns)));
    // Leaves as near their Newton step as XGBoost allows (its default shrinks them).
    booster.set("lambda", "1e-5");
  } else {
    booster.set("colsample_bytree", std::to_string(p.column_sample));
  }
  booster.set("nthread", std::to_string(p.threads));
  booster.set("seed", std::to_string(p.seed));
  booster.set("verbosity", "0");
  for (int round = 0; round < p.rounds; ++round) check_xgboost(XGBoosterUpdateOneIter(booster.handle, round, train.handle), "training");
  bst_ulong length = 0;
  const char* bytes = nullptr;
  check_xgboost(XGBoosterSaveModelToBuffer(booster.handle, "{\"format\": \"ubj\"}", &length, &bytes), "saving");
  return std::string(bytes, bytes + length);
}

// XGBoost's random-forest mode: `trees` trees per label of depth 12, each on
// 63 % of the rows (the fraction of distinct rows in a bootstrap sample), one
// round at learning rate 1.
inline Xgboost_parameters xgboost_random_forest(int trees)
{
  Xgboost_parameters p;
  p.forest_trees = trees;
  p.rounds = 1;
  p.max_depth = 12;
  p.learning_rate = 1;
  p.subsample = 0.63;
  return p;
}

inline std::vector<double> xgboost_predict(const std::string& model, const std::vector<float>& features,
                                           std::size_t columns, std::size_t label_count, int threads)
{
  Xgboost_matrix data(features, columns);
  Xgboost_booster booster(nullptr, 0);
  // A model that XGBoost cannot load is a file that cannot be read as asked.
  try {
    check_xgboost(XGBoosterLoadModelFromBuffer(booster.handle, model.data(), model.size()), "loading the model");
  } catch (const std::runtime_error& e) {
    throw Invalid_face_labeling_model(e.what());
  }
  booster.set("nthread", std::to_string(threads));
  bst_ulong length = 0;
  const float* result = nullptr;
  check_xgboost(XGBoosterPredict(booster.handle, data.handle, 0, 0, 0, &length, &result), "prediction");
  const std::size_t rows = features.size() / columns;
  if (length != rows * label_count)
    throw std::runtime_error("XGBoost prediction: " + std::to_string(length) + " values for " + std::to_string(rows) +
                             " rows of " + std::to_string(label_count) + " labels (the model has another label count)");
  // Finite leaf values can still sum beyond a float (a corrupt old model file).
  for (bst_ulong i = 0; i < length; ++i)
    if (!std::isfinite(result[i]))
      throw std::runtime_error("XGBoost prediction: a non-finite probability (row " + std::to_string(i / label_count) +
                               "): the model is corrupt");
  return std::vector<double>(result, result + length);
}

} // namespace internal
} // namespace Topological_signatures_3
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIGNATURES_3_SEGMENTATION_INTERNAL_XGBOOST_CLASSIFIER_H
