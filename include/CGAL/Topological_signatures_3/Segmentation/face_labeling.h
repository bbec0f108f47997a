// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_TOPOLOGICAL_SIGNATURES_3_SEGMENTATION_FACE_LABELING_H
#define CGAL_TOPOLOGICAL_SIGNATURES_3_SEGMENTATION_FACE_LABELING_H

/// \file face_labeling.h
/// Supervised face labeling (the paper's Section 5.2, after Kalogerakis et al.
/// 2010): a classifier trained on the per-face features of labeled meshes
/// gives label probabilities, smoothed by a CRF whose weight is chosen by
/// leaving one training shape out; or the paper's kNN baseline.
/// The XGBoost classifiers need `CGAL::Topological_signatures_3_XGBoost_support`.

#include <CGAL/Topological_signatures_3/Segmentation/Face_feature_options.h>
#include <CGAL/Topological_signatures_3/Segmentation/Face_labeling_model.h>
#include <CGAL/Topological_signatures_3/Segmentation/crf_face_labeling.h>
#include <CGAL/Topological_signatures_3/Segmentation/internal/Xgboost_classifier.h>
#include <CGAL/Topological_signatures_3/Segmentation/knn_face_labeling.h>
#include <CGAL/Topological_signatures_3/Segmentation/segmentation_evaluation.h>
#include <CGAL/Topological_signatures_3/internal/splitmix64.h>
#include <CGAL/Topological_signatures_3/parameters.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/tags.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <numeric>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Topological_signatures_3 {

namespace internal {

// The rows of `faces` (or of every face) of a row-major matrix, in single
// precision, as the classifiers read them.
inline std::vector<float> float_rows(const std::vector<double>& rows, std::size_t columns,
                                     const std::vector<std::size_t>* faces = nullptr)
{
  if (!faces) return std::vector<float>(rows.begin(), rows.end());
  std::vector<float> out;
  out.reserve(faces->size() * columns);
  for (std::size_t f : *faces)
    for (std::size_t c = 0; c < columns; ++c) out.push_back(static_cast<float>(rows[f * columns + c]));
  return out;
}

// The rows of a face feature map, in the order of `faces(tm)`, each of `columns` values.
template <typename TriangleMesh, typename FaceFeatureMap>
std::vector<double> feature_matrix(const TriangleMesh& tm, FaceFeatureMap features, std::size_t columns)
{
  std::vector<double> rows;
  rows.reserve(static_cast<std::size_t>(num_faces(tm)) * columns);
  std::size_t i = 0;
  for (auto f : faces(tm)) {
    const std::vector<double>& row = get(features, f); // no copy when the map returns a reference
    if (row.size() != columns)
      throw std::invalid_argument("face " + std::to_string(i) + " has " + std::to_string(row.size()) +
                                  " features where the model has " + std::to_string(columns));
    rows.insert(rows.end(), row.begin(), row.end());
    ++i;
  }
  return rows;
}

// XGBoost's thread count: 1 with CGAL::Sequential_tag, else `number_of_threads` (0: all cores).
template <typename ConcurrencyTag, typename NamedParameters>
int classifier_threads(const NamedParameters& np)
{
  if (std::is_same<ConcurrencyTag, CGAL::Sequential_tag>::value) return 1;
  return parameters::choose_parameter(parameters::get_parameter(np, internal_np::number_of_threads), 0);
}

// `count` distinct face ids out of `n`, sorted (all when n <= count), drawn
// with SplitMix64 from `seed`: the same on every platform.
inline std::vector<std::size_t> sample_faces(std::size_t n, std::size_t count, std::uint64_t seed)
{
  std::vector<std::size_t> ids(n);
  std::iota(ids.begin(), ids.end(), std::size_t(0));
  if (n <= count) return ids;
  for (std::size_t i = 0; i < count; ++i) std::swap(ids[i], ids[i + splitmix64(seed) % (n - i)]);
  ids.resize(count);
  std::sort(ids.begin(), ids.end());
  return ids;
}

} // namespace internal

/// \ingroup PkgTopologicalSignatures3Segmentation
/// The labeled meshes a face labeler is trained on: per shape, its feature
/// rows, its labels, its face adjacency (for the choice of the CRF weight)
/// and, optionally, reference segmentations to choose that weight against.
class Face_labeling_training_set
{
public:
  struct Shape
  {
    std::vector<double> rows;                              ///< row-major, in the order of `faces(tm)`
    std::vector<std::size_t> labels;                       ///< one per face
    Face_adjacency adjacency;                              ///< `face_adjacency(tm)`
    std::vector<std::vector<std::size_t> > segmentations;  ///< segment ids per face, possibly none
  };

  /// A set of shapes whose features are made as `features` says.
  explicit Face_labeling_training_set(const Face_feature_options& features = Face_feature_options())
      : m_features(features), m_names(face_feature_names(features))
  {
    check_face_feature_options(features);
  }

  /// Adds a triangle mesh, the features of its faces (`compute_face_features()`
  /// with this set's options) and their labels.
  ///
  /// \tparam TriangleMesh a model of `FaceListGraph` whose faces are triangles.
  /// \tparam FaceFeatureMap a model of `ReadablePropertyMap` with
  ///         `boost::graph_traits<TriangleMesh>::%face_descriptor` as key type and
  ///         `std::vector<double>` as value type.
  /// \tparam FaceLabelMap a model of `ReadablePropertyMap` with
  ///         `boost::graph_traits<TriangleMesh>::%face_descriptor` as key type and
  ///         an integer type as value type, values in `[0, max_face_label_count)`.
  /// \tparam NamedParameters a sequence of named parameters.
  ///
  /// \param tm the mesh, with at least one face.
  /// \param features the feature rows of the faces, each of `feature_names().size()` values.
  /// \param labels the label of each face.
  /// \param np an optional sequence of named parameters among the ones listed below.
  ///
  /// \cgalNamedParamsBegin
  ///   \cgalParamNBegin{reference_segmentations}
  ///     \cgalParamDescription{segmentations of the mesh that the CRF weight is chosen against, as a benchmark
  ///                           scores them: each a segment id per face, in the order of `faces(tm)`}
  ///     \cgalParamType{`std::vector<std::vector<std::size_t>>`}
  ///     \cgalParamDefault{none: the segments of the labels (their connected components)}
  ///     \cgalParamExtra{Each segmentation has one id per face of `tm`.}
  ///   \cgalParamNEnd
  /// \cgalNamedParamsEnd
  ///
  /// \throws std::invalid_argument on a mesh without faces or not made of
  ///         triangles, rows of another length than the features', a label
  ///         out of range, a segmentation of another face count.
  template <typename TriangleMesh, typename FaceFeatureMap, typename FaceLabelMap,
            typename NamedParameters = parameters::Default_named_parameters>
  void add_shape(const TriangleMesh& tm, FaceFeatureMap features, FaceLabelMap labels,
                 const NamedParameters& np = parameters::default_values())
  {
    const std::size_t nf = static_cast<std::size_t>(num_faces(tm));
    if (nf == 0) throw std::invalid_argument("a training mesh has no faces");
    Shape s;
    s.adjacency = face_adjacency(tm);
    s.rows = internal::feature_matrix(tm, features, m_names.size());
    for (auto f : faces(tm)) {
      const auto label = get(labels, f);
      if (!(label >= 0) || static_cast<std::size_t>(label) >= max_face_label_count)
        throw std::invalid_argument("a face label out of [0, " + std::to_string(max_face_label_count) + ")");
      s.labels.push_back(static_cast<std::size_t>(label));
    }
    s.segmentations = parameters::choose_parameter(
        parameters::get_parameter(np, internal_np::reference_segmentations), s.segmentations);
    for (const std::vector<std::size_t>& segmentation : s.segmentations)
      if (segmentation.size() != nf)
        throw std::invalid_argument("a reference segmentation of " + std::to_string(segmentation.size()) +
                                    " faces for a mesh of " + std::to_string(nf));
    m_shapes.push_back(std::move(s));
  }

  std::size_t number_of_shapes() const { return m_shapes.size(); }
  const Shape& shape(std::size_t i) const { return m_shapes[i]; }
  const Face_feature_options& feature_options() const { return m_features; }
  const std::vector<std::string>& feature_names() const { return m_names; }

private:
  Face_feature_options m_features;
  std::vector<std::string> m_names;
  std::vector<Shape> m_shapes;
};

namespace internal {

// An XGBoost model trained on every `stride`-th sampled face of `shapes` (the
// samples are random, so a stride keeps a random subset).
inline std::string train_xgboost_on(const Face_labeling_training_set& set, const std::vector<std::size_t>& shapes,
                                    const std::vector<std::vector<std::size_t> >& samples, std::size_t label_count,
                                    const Xgboost_parameters& parameters, std::size_t stride = 1)
{
  const std::size_t columns = set.feature_names().size();
  std::vector<float> x, y;
  for (std::size_t i : shapes) {
    const Face_labeling_training_set::Shape& s = set.shape(i);
    std::vector<std::size_t> faces;
    for (std::size_t k = 0; k < samples[i].size(); k += stride) faces.push_back(samples[i][k]);
    const std::vector<float> rows = float_rows(s.rows, columns, &faces);
    x.insert(x.end(), rows.begin(), rows.end());
    for (std::size_t f : faces) y.push_back(static_cast<float>(s.labels[f]));
  }
  return xgboost_train(x, columns, y, label_count, parameters);
}

} // namespace internal

/// \ingroup PkgTopologicalSignatures3Segmentation
/// Trains a face labeler on a training set.
///
/// The forest and the boosted trees are trained on `samples_per_shape` faces
/// drawn per shape (with a fixed seed), unweighted, as XGBoost `multi:softprob`
/// models: the forest grows `number_of_trees` histogram trees per label of
/// depth 12, each on 63 % of the rows and `sqrt(features)` features per split;
/// the boosted trees `boosting_rounds` rounds of depth 6 at learning rate 0.2,
/// rows and features subsampled at 0.7.  The CRF weight is `smoothness` when
/// given, else chosen in `smoothness_grid`: each training shape is left out in
/// turn and labeled by a model of the others (half the faces, half the trees
/// or rounds, at least 10), and the weight of the lowest mean Rand index error
/// against its reference segmentations (or the segments of its labels) wins.
/// The kNN baseline keeps the sampled faces and their labels: each face takes
/// the majority label of its 100 nearest training faces, no CRF.
///
/// \tparam ConcurrencyTag `CGAL::Sequential_tag` (the default: one thread) or
///         `CGAL::Parallel_tag` / `CGAL::Parallel_if_available_tag` (XGBoost's threads).
///         The model does not depend on it.
/// \param set the training shapes (the kNN baseline: features of the signature alone).
/// \param np an optional sequence of named parameters among the ones listed below.
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{face_classifier}
///     \cgalParamDescription{the classifier}
///     \cgalParamType{`Face_classifier`}
///     \cgalParamDefault{`Face_classifier::random_forest`}
///   \cgalParamNEnd
///   \cgalParamNBegin{number_of_trees}
///     \cgalParamDescription{the forest's trees per label}
///     \cgalParamType{int, from 1 to 10000}
///     \cgalParamDefault{100}
///   \cgalParamNEnd
///   \cgalParamNBegin{boosting_rounds}
///     \cgalParamDescription{the boosted trees' rounds}
///     \cgalParamType{int, from 1 to 100000}
///     \cgalParamDefault{60}
///   \cgalParamNEnd
///   \cgalParamNBegin{samples_per_shape}
///     \cgalParamDescription{training faces drawn per shape (all when fewer)}
///     \cgalParamType{std::size_t, at least 1}
///     \cgalParamDefault{6000}
///   \cgalParamNEnd
///   \cgalParamNBegin{smoothness}
///     \cgalParamDescription{the CRF weight, instead of choosing it}
///     \cgalParamType{double, finite and non-negative}
///     \cgalParamDefault{chosen in `smoothness_grid`}
///   \cgalParamNEnd
///   \cgalParamNBegin{smoothness_grid}
///     \cgalParamDescription{the CRF weights tried (with one training shape, the first is taken)}
///     \cgalParamType{`std::vector<double>`, finite and non-negative}
///     \cgalParamDefault{`{0, 0.02, 0.05, 0.1, 0.2, 0.5}`}
///   \cgalParamNEnd
///   \cgalParamNBegin{knn_metric}
///     \cgalParamDescription{the kNN baseline's metric}
///     \cgalParamType{`Knn_metric`}
///     \cgalParamDefault{`Knn_metric::chebyshev`, the paper's}
///   \cgalParamNEnd
///   \cgalParamNBegin{number_of_threads}
///     \cgalParamDescription{XGBoost's threads with a parallel `ConcurrencyTag`, 0 for all cores}
///     \cgalParamType{int}
///     \cgalParamDefault{0}
///   \cgalParamNEnd
///   \cgalParamNBegin{progress_callback}
///     \cgalParamDescription{called as `bool(std::size_t done, std::size_t total)` after each
///       leave-one-out fold; returning `false` stops the training}
///     \cgalParamType{a callable}
///     \cgalParamDefault{none}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// \returns the model; `label_count` is 0 when the callback stopped the training.
/// \throws std::invalid_argument on an empty set, parameters out of range, a
///         kNN baseline on features other than the signature alone.
template <typename ConcurrencyTag = CGAL::Sequential_tag,
          typename NamedParameters = parameters::Default_named_parameters>
Face_labeling_model train_face_labeling_model(const Face_labeling_training_set& set,
                                              const NamedParameters& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  using parameters::is_default_parameter;
  if (set.number_of_shapes() == 0) throw std::invalid_argument("train_face_labeling_model: no training shape");
  Face_labeling_model model;
  model.classifier = choose_parameter(get_parameter(np, internal_np::face_classifier), Face_classifier::random_forest);
  model.features = set.feature_options();
  model.feature_names = set.feature_names();
  const int trees = choose_parameter(get_parameter(np, internal_np::number_of_trees), 100);
  const int rounds = choose_parameter(get_parameter(np, internal_np::boosting_rounds), 60);
  const std::size_t per_shape =
      static_cast<std::size_t>(choose_parameter(get_parameter(np, internal_np::samples_per_shape), 6000));
  const int threads = internal::classifier_threads<ConcurrencyTag>(np);
  const bool fixed = !is_default_parameter<NamedParameters, internal_np::smoothness_t>::value;
  std::vector<double> grid = choose_parameter(get_parameter(np, internal_np::smoothness_grid),
                                              std::vector<double>{0, 0.02, 0.05, 0.1, 0.2, 0.5});
  if (fixed) grid = {static_cast<double>(choose_parameter(get_parameter(np, internal_np::smoothness), 0.))};
  if (trees < 1 || trees > 10000) throw std::invalid_argument("number_of_trees must be from 1 to 10000");
  if (rounds < 1 || rounds > 100000) throw std::invalid_argument("boosting_rounds must be from 1 to 100000");
  if (per_shape < 1) throw std::invalid_argument("samples_per_shape must be at least 1");
  if (grid.empty()) throw std::invalid_argument("the smoothness grid is empty");
  for (double w : grid)
    if (!(w >= 0) || !std::isfinite(w)) throw std::invalid_argument("a CRF weight must be finite and non-negative");
  const bool knn = model.classifier == Face_classifier::nearest_neighbours;
  if (knn && (model.features.with_classical || model.features.with_hks || !model.features.with_signature))
    throw std::invalid_argument("the kNN baseline works on the signature alone (no classical features, no HKS)");

  const std::size_t n = set.number_of_shapes(), columns = model.feature_names.size();
  std::vector<std::vector<std::size_t> > samples(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Face_labeling_training_set::Shape& s = set.shape(i);
    samples[i] = internal::sample_faces(s.labels.size(), per_shape, 1000 + i);
    for (std::size_t l : s.labels) model.label_count = (std::max)(model.label_count, l + 1);
  }
  if (knn) {
    model.knn_metric = choose_parameter(get_parameter(np, internal_np::knn_metric), Knn_metric::chebyshev);
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t f : samples[i]) {
        const std::vector<double>& rows = set.shape(i).rows;
        model.knn_rows.insert(model.knn_rows.end(), rows.begin() + f * columns, rows.begin() + (f + 1) * columns);
        model.knn_labels.push_back(set.shape(i).labels[f]);
      }
    model.payload = internal::pack_knn_payload(model.knn_rows, columns, model.knn_labels);
    return model;
  }

  internal::Xgboost_parameters xgb =
      model.classifier == Face_classifier::random_forest ? internal::xgboost_random_forest(trees)
                                                         : internal::Xgboost_parameters();
  if (model.classifier == Face_classifier::boosted_trees) xgb.rounds = rounds;
  xgb.threads = threads;
  model.smoothness = grid.front();
  if (grid.size() > 1 && n > 1) {
    // Half the faces and half the rounds or trees (not below 10 nor above the
    // final model's): the weight is chosen on models a quarter as costly as
    // the final one, which leaves its choice nearly unchanged.
    const auto halved = [](int k) { return (std::max)((std::min)(10, k), k / 2); };
    internal::Xgboost_parameters half = xgb;
    half.rounds = halved(xgb.rounds);
    half.forest_trees = halved(xgb.forest_trees);
    std::vector<double> error(grid.size(), 0.);
    for (std::size_t out = 0; out < n; ++out) {
      std::vector<std::size_t> others;
      for (std::size_t i = 0; i < n; ++i)
        if (i != out) others.push_back(i);
      const std::string fold = internal::train_xgboost_on(set, others, samples, model.label_count, half, 2);
      const Face_labeling_training_set::Shape& s = set.shape(out);
      const std::vector<double> p =
          internal::xgboost_predict(fold, internal::float_rows(s.rows, columns), columns, model.label_count, threads);
      const std::vector<std::vector<std::size_t> > label_segments =
          s.segmentations.empty()
              ? std::vector<std::vector<std::size_t> >{label_connected_components(s.labels, s.adjacency.edges)}
              : std::vector<std::vector<std::size_t> >{};
      const std::vector<std::vector<std::size_t> >& references =
          s.segmentations.empty() ? label_segments : s.segmentations;
      for (std::size_t g = 0; g < grid.size(); ++g) {
        const std::vector<std::size_t> labels = crf_face_labeling(p, model.label_count, s.adjacency, grid[g]);
        const std::vector<std::size_t> segments = label_connected_components(labels, s.adjacency.edges);
        error[g] += mean_rand_index_error(segments, references) / double(n);
      }
      if constexpr (!is_default_parameter<NamedParameters, internal_np::progress_callback_t>::value) {
        if (!get_parameter(np, internal_np::progress_callback)(out + 1, n)) {
          model.label_count = 0;
          return model;
        }
      }
    }
    std::size_t best = 0;
    for (std::size_t g = 1; g < grid.size(); ++g)
      if (error[g] < error[best]) best = g;
    model.smoothness = grid[best];
    for (std::size_t g = 0; g < grid.size(); ++g) model.smoothness_errors.emplace_back(grid[g], error[g]);
  }
  std::vector<std::size_t> all(n);
  std::iota(all.begin(), all.end(), std::size_t(0));
  model.payload = internal::train_xgboost_on(set, all, samples, model.label_count, xgb);
  return model;
}

/// \ingroup PkgTopologicalSignatures3Segmentation
/// Labels the faces of a triangle mesh with a model of `train_face_labeling_model()`.
///
/// \tparam ConcurrencyTag as for `train_face_labeling_model()`; the labels do not depend on it.
/// \tparam TriangleMesh a model of `FaceListGraph` whose faces are triangles.
/// \tparam FaceFeatureMap a model of `ReadablePropertyMap` with
///         `boost::graph_traits<TriangleMesh>::%face_descriptor` as key type and
///         `std::vector<double>` as value type.
/// \tparam FaceLabelMap a model of `WritablePropertyMap` with
///         `boost::graph_traits<TriangleMesh>::%face_descriptor` as key type and
///         an integer type as value type.
/// \tparam NamedParameters a sequence of named parameters.
///
/// \param model the model.
/// \param tm the mesh.
/// \param features the features of the faces: `compute_face_features()` with
///        `model.features`, each row of `model.feature_names.size()` values.
/// \param labels receives the label of each face.
/// \param np an optional sequence of named parameters among the ones listed below;
///        the kNN baseline reads none of them.
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{smoothness}
///     \cgalParamDescription{the CRF weight, instead of the model's; 0 gives the most probable label of each face}
///     \cgalParamType{`double`}
///     \cgalParamDefault{`model.smoothness`}
///     \cgalParamExtra{finite and non-negative}
///   \cgalParamNEnd
///   \cgalParamNBegin{number_of_threads}
///     \cgalParamDescription{XGBoost's threads with a parallel `ConcurrencyTag` (one thread with
///                           `CGAL::Sequential_tag`), 0 for all cores}
///     \cgalParamType{`int`}
///     \cgalParamDefault{0}
///   \cgalParamNEnd
///   \cgalParamNBegin{label_probabilities}
///     \cgalParamDescription{receives the classifier's probabilities before the CRF, faces x labels, row-major
///                           (faces in the order of `faces(tm)`)}
///     \cgalParamType{`std::vector<double>*`}
///     \cgalParamDefault{`nullptr`: not kept}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// \throws std::invalid_argument on rows of another length than the model's
///         features, a mesh that is not made of triangles, or a negative or
///         non-finite `smoothness`;
///         Invalid_face_labeling_model when XGBoost cannot load the model;
///         std::runtime_error when it gives other counts or non-finite values.
template <typename ConcurrencyTag = CGAL::Sequential_tag, typename TriangleMesh, typename FaceFeatureMap,
          typename FaceLabelMap, typename NamedParameters = parameters::Default_named_parameters>
void label_faces(const Face_labeling_model& model, const TriangleMesh& tm, FaceFeatureMap features,
                 FaceLabelMap labels, const NamedParameters& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  typedef typename boost::property_traits<FaceLabelMap>::value_type Label;
  const std::size_t columns = model.feature_names.size();
  const std::vector<double> rows = internal::feature_matrix(tm, features, columns);
  std::vector<std::size_t> result;
  if (model.classifier == Face_classifier::nearest_neighbours) {
    const Knn_index index(model.knn_rows, columns, model.knn_metric);
    result = knn_labels(index, model.knn_labels, rows, columns, model.neighbours);
  } else {
    const int threads = internal::classifier_threads<ConcurrencyTag>(np);
    std::vector<double> p = internal::xgboost_predict(model.payload, internal::float_rows(rows, columns), columns,
                                                      model.label_count, threads);
    const double smoothness = choose_parameter(get_parameter(np, internal_np::smoothness), model.smoothness);
    std::vector<double>* out = choose_parameter(get_parameter(np, internal_np::label_probabilities),
                                                static_cast<std::vector<double>*>(nullptr));
    result = crf_face_labeling(p, model.label_count, face_adjacency(tm), smoothness);
    if (out) *out = std::move(p);
  }
  std::size_t i = 0;
  for (auto f : faces(tm)) put(labels, f, static_cast<Label>(result[i++]));
}

} // namespace Topological_signatures_3
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIGNATURES_3_SEGMENTATION_FACE_LABELING_H
