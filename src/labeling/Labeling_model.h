// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef TOPOSIG_LABELING_MODEL_H
#define TOPOSIG_LABELING_MODEL_H

// The file written by `toposig train` and read by `toposig label`: a text
// header that records everything the labeling must reproduce (classifier,
// label count, feature names and options, CRF weight), then the classifier's
// bytes.  Per-face label files: one whole number per line.

#include "Face_features.h"

#include <cstddef>
#include <string>
#include <vector>

namespace toposig {

/// Label values go from 0 to max_label_count - 1 in a model: a classifier has
/// one output per label value, so a stray huge value would cost time and memory
/// in proportion (part labels are small indices, as in the .lab files).
constexpr std::size_t max_label_count = 1024;

/// The classifiers of `train --classifier`, which model files name: "forest"
/// and "xgboost" (boosted trees) are XGBoost models, "knn" the kNN baseline.
inline bool known_classifier(const std::string& name) { return name == "forest" || name == "xgboost" || name == "knn"; }

struct Labeling_model
{
  std::string classifier;              // "xgboost" (boosted trees), "forest" (an XGBoost random forest) or "knn"
  std::size_t label_count = 0;
  Feature_options features;            // with_signature, with_classical, with_hks, signature_dim, signature_quantiles
  std::vector<std::string> feature_names;
  double smoothness = 0;               // CRF weight (forest and xgboost only)
  std::size_t neighbours = 100;        // knn only
  std::string knn_metric = "euclidean"; // knn only: "chebyshev" or "euclidean" (the only one of version 1 files)
  std::string payload;                 // XGBoost model bytes, or the kNN training set
  // A kNN model as read_model() unpacked and checked it (empty otherwise): the
  // training faces' rows (row-major) and labels.
  std::vector<double> knn_rows;
  std::vector<std::size_t> knn_labels;
};

void write_model(const std::string& path, const Labeling_model& model);
/// Throws `Usage_error` naming the file and the problem.
Labeling_model read_model(const std::string& path);

/// The kNN payload: the training rows (row-major) and their labels.
std::string pack_knn_payload(const std::vector<double>& rows, std::size_t columns, const std::vector<std::size_t>& labels);
void unpack_knn_payload(const std::string& payload, std::size_t columns, std::vector<double>& rows,
                        std::vector<std::size_t>& labels);

/// One whole number from 0 to `largest` per line (blank lines and `#` comments
/// skipped); throws `Usage_error` unless there are exactly `expected` of them.
std::vector<std::size_t> read_face_labels(const std::string& path, std::size_t expected, long long largest = 1 << 20);
/// The same for a segmentation (`.seg`: a segment id per face), with messages
/// that say so.
std::vector<std::size_t> read_face_segments(const std::string& path, std::size_t expected);
void write_face_labels(const std::string& path, const std::vector<std::size_t>& labels);

} // namespace toposig

#endif // TOPOSIG_LABELING_MODEL_H
