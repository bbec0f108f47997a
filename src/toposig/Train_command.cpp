// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

// `toposig train`: a face labeler trained on meshes and their per-face labels
// (the paper's Section 5.2, after Kalogerakis et al. 2010).

#include "Commands.h"
#include "Feature_options_cli.h"
#include "Labeling_model.h"
#include "Mesh_io.h"
#include "Progress.h"
#include "Splitmix64.h"
#include "Text_input.h"
#include "Xgboost_classifier.h"

#include <CGAL/Topological_signatures_3/Segmentation/crf_face_labeling.h>
#include <CGAL/Topological_signatures_3/Segmentation/knn_face_labeling.h>
#include <CGAL/Topological_signatures_3/Segmentation/segmentation_evaluation.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <iostream>
#include <memory>
#include <numeric>

namespace toposig {

namespace TS = CGAL::Topological_signatures_3;

namespace {

struct Train_options
{
  std::vector<std::string> files;
  std::string output, classifier = "forest", knn_metric = "chebyshev";
  Feature_option_values features;
  long long samples_per_shape = 6000, trees = 100, rounds = 60;
  double smoothness = 0;
  std::string grid = "0,0.02,0.05,0.1,0.2,0.5", segmentations;
  CLI::Option *knn_metric_option = nullptr, *trees_option = nullptr, *rounds_option = nullptr,
              *smoothness_option = nullptr, *grid_option = nullptr;
};

// A deterministic generator (the same draws on every platform, unlike the
// standard distributions).
struct Random
{
  std::uint64_t state;
  std::uint64_t next() { return splitmix64(state); }
};

// `count` distinct face ids out of `n`, sorted (all when n <= count).
std::vector<std::size_t> sample_faces(std::size_t n, std::size_t count, std::uint64_t seed)
{
  std::vector<std::size_t> ids(n);
  std::iota(ids.begin(), ids.end(), std::size_t(0));
  if (n <= count) return ids;
  Random random{seed};
  for (std::size_t i = 0; i < count; ++i) std::swap(ids[i], ids[i + random.next() % (n - i)]);
  ids.resize(count);
  std::sort(ids.begin(), ids.end());
  return ids;
}

std::vector<double> parse_number_list(const std::string& text, const std::string& what)
{
  if (text.empty()) throw Usage_error(what + " is empty");
  std::vector<double> values;
  for (const std::string& item : comma_separated_items(text)) {
    std::size_t used = 0;
    double x = -1;
    try {
      x = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != item.size() || !(x >= 0) || !std::isfinite(x))
      throw Usage_error(what + " must be non-negative numbers separated by commas");
    if (std::find(values.begin(), values.end(), x) != values.end())
      throw Usage_error(what + " lists " + item + " twice");
    values.push_back(x);
  }
  return values;
}

struct Training_shape
{
  std::string mesh_path;
  Face_features features;
  std::vector<std::size_t> labels;
  std::vector<std::size_t> sample; // the faces used for training
  std::vector<std::vector<std::size_t> > segmentations; // what the CRF weight is chosen against, if given
};

// The segmentations of `mesh_path` in `dir`: NAME.seg and NAME_*.seg for
// .../NAME.off, in the order of their names.
std::vector<std::vector<std::size_t> > read_segmentations_of(const std::string& mesh_path, const std::string& dir,
                                                             std::size_t faces)
{
  namespace fs = std::filesystem;
  const std::string stem = fs::path(mesh_path).stem().string();
  std::error_code error;
  if (!fs::is_directory(dir, error)) throw Usage_error("--segmentations " + dir + ": not a folder");
  std::vector<std::string> files;
  for (const fs::directory_entry& e : fs::directory_iterator(dir, error)) {
    const std::string name = e.path().filename().string();
    const bool named = name == stem + ".seg" ||
                       (name.size() > stem.size() + 5 && name.compare(0, stem.size() + 1, stem + "_") == 0 &&
                        name.compare(name.size() - 4, 4, ".seg") == 0);
    if (named) files.push_back(e.path().string());
  }
  if (error) throw Usage_error("--segmentations " + dir + ": cannot list the folder (" + error.message() + ")");
  if (files.empty())
    throw Usage_error("--segmentations " + dir + ": no " + stem + ".seg nor " + stem + "_*.seg for " + mesh_path);
  std::sort(files.begin(), files.end());
  std::vector<std::vector<std::size_t> > result;
  for (const std::string& f : files) result.push_back(read_face_segments(f, faces));
  return result;
}

std::vector<float> rows_of(const Training_shape& s, const std::vector<std::size_t>& faces)
{
  std::vector<float> out;
  out.reserve(faces.size() * s.features.columns);
  for (std::size_t f : faces)
    for (std::size_t c = 0; c < s.features.columns; ++c)
      out.push_back(static_cast<float>(s.features.values[f * s.features.columns + c]));
  return out;
}

// Trains on every `stride`-th face of the samples of `shapes` (the samples
// are random, so a stride keeps a random subset).
std::string train_xgboost(const std::vector<const Training_shape*>& shapes, std::size_t label_count,
                          const Xgboost_parameters& parameters, std::size_t stride = 1)
{
  std::vector<float> x, y;
  std::size_t columns = 0;
  for (const Training_shape* s : shapes) {
    std::vector<std::size_t> faces;
    for (std::size_t i = 0; i < s->sample.size(); i += stride) faces.push_back(s->sample[i]);
    const std::vector<float> rows = rows_of(*s, faces);
    x.insert(x.end(), rows.begin(), rows.end());
    for (std::size_t f : faces) y.push_back(static_cast<float>(s->labels[f]));
    columns = s->features.columns;
  }
  return xgboost_train(x, columns, y, label_count, parameters);
}

int run_train(const Train_options& o)
{
  const std::vector<std::string>& files = o.files;
  if (files.empty() || files.size() % 2 != 0) throw Usage_error("give pairs of MESH LABELS (see --help)");
  Labeling_model model;
  // The forest by default: on the Princeton benchmark it gave the lowest error
  // (segmentation.md).
  model.classifier = o.classifier;
  if (o.rounds_option->count() > 0 && model.classifier != "xgboost")
    throw Usage_error("--rounds is for --classifier xgboost (boosting rounds: the default forest takes --trees)");
  if (o.trees_option->count() > 0 && model.classifier != "forest")
    throw Usage_error("--trees is for --classifier forest (the default)");
  model.features = o.features.features();
  if (model.classifier == "knn") {
    if (o.features.without_signature)
      throw Usage_error("the knn classifier works on the signature: no --without-signature");
    if (o.features.without_hks)
      throw Usage_error("--without-hks is for --classifier forest or xgboost (knn uses the signature alone)");
    model.features.with_hks = false;
    model.features.with_classical = false;
    if (o.smoothness_option->count() > 0 || o.grid_option->count() > 0 || !o.segmentations.empty())
      throw Usage_error("the knn classifier has no CRF smoothness");
    model.knn_metric = o.knn_metric;
  } else if (o.knn_metric_option->count() > 0) {
    throw Usage_error("--knn-metric is for --classifier knn");
  }
  model.feature_names = face_feature_names(model.features);
  const std::size_t per_shape = static_cast<std::size_t>(o.samples_per_shape);
  Xgboost_parameters xgb =
      model.classifier == "forest" ? random_forest(static_cast<int>(o.trees)) : Xgboost_parameters();
  if (model.classifier == "xgboost") xgb.rounds = static_cast<int>(o.rounds);
  xgb.threads = model.features.threads;
  const std::vector<double> grid = o.smoothness_option->count() > 0 ? std::vector<double>{o.smoothness}
                                                                    : parse_number_list(o.grid, "--smoothness-grid");

  const bool grid_given = o.grid_option->count() > 0;
  if ((grid_given || !o.segmentations.empty()) && files.size() == 2 && model.classifier != "knn")
    throw Usage_error(
        std::string(grid_given ? "--smoothness-grid" : "--segmentations") +
        " needs two training shapes or more (the weight is chosen by leaving one out); give --smoothness W for one");
  std::vector<Training_shape> shapes(files.size() / 2);
  // Every mesh and label file is read and checked before the first (costly) features.
  std::vector<Mesh> meshes(shapes.size());
  for (std::size_t i = 0; i < shapes.size(); ++i) {
    Training_shape& s = shapes[i];
    s.mesh_path = files[2 * i];
    meshes[i] = read_mesh(s.mesh_path);
    require_vertices_and_edges(meshes[i], s.mesh_path);
    // One classifier output per label value: the values must be small.
    s.labels = read_face_labels(files[2 * i + 1], meshes[i].number_of_faces(), max_label_count - 1);
    if (!o.segmentations.empty())
      s.segmentations = read_segmentations_of(s.mesh_path, o.segmentations, meshes[i].number_of_faces());
  }
  for (std::size_t i = 0; i < shapes.size(); ++i) {
    Training_shape& s = shapes[i];
    const Mesh mesh = std::move(meshes[i]);
    s.features = compute_face_features(mesh, s.mesh_path, model.features);
    s.sample = sample_faces(mesh.number_of_faces(), per_shape, 1000 + i);
    for (std::size_t l : s.labels) model.label_count = (std::max)(model.label_count, l + 1);
  }
  const auto start = std::chrono::steady_clock::now();
  if (model.classifier == "knn") {
    std::vector<double> rows;
    std::vector<std::size_t> labels;
    for (const Training_shape& s : shapes)
      for (std::size_t f : s.sample) {
        rows.insert(rows.end(), s.features.values.begin() + f * s.features.columns,
                    s.features.values.begin() + (f + 1) * s.features.columns);
        labels.push_back(s.labels[f]);
      }
    model.payload = pack_knn_payload(rows, model.feature_names.size(), labels);
  } else {
    // The CRF weight: leave one training shape out, label it with a model of
    // the others (half the faces and rounds or trees), keep the weight of the grid with the lowest mean Rand index
    // error against its labels' segments (or, with --segmentations, the mean
    // error against its segmentations, as the benchmark scores).
    model.smoothness = grid.front();
    if (grid.size() > 1 && shapes.size() > 1) {
      std::vector<double> error(grid.size(), 0.);
      for (std::size_t out = 0; out < shapes.size(); ++out) {
        std::vector<const Training_shape*> others;
        for (std::size_t i = 0; i < shapes.size(); ++i)
          if (i != out) others.push_back(&shapes[i]);
        // Half the faces and half the rounds or trees (not below 10 nor above
        // R or T): the weight is chosen on models a quarter as costly as the
        // final one, which leaves its choice nearly unchanged.
        auto halved = [](int n) { return (std::max)((std::min)(10, n), n / 2); };
        Xgboost_parameters half = xgb;
        half.rounds = halved(xgb.rounds);
        half.forest_trees = halved(xgb.forest_trees);
        const std::string fold = train_xgboost(others, model.label_count, half, 2);
        const Training_shape& s = shapes[out];
        const std::vector<double> p = xgboost_predict(fold, as_float(s.features.values), s.features.columns,
                                                      model.label_count, xgb.threads);
        const TS::Face_adjacency adjacency = adjacency_of(s.features);
        // What the labeling is scored against: the segmentations, or the segments of the labels.
        const std::vector<std::vector<std::size_t>> label_segments =
            s.segmentations.empty()
                ? std::vector<std::vector<std::size_t>>{TS::label_connected_components(s.labels, s.features.adjacency)}
                : std::vector<std::vector<std::size_t>>{};
        const std::vector<std::vector<std::size_t>>& references =
            s.segmentations.empty() ? label_segments : s.segmentations;
        for (std::size_t g = 0; g < grid.size(); ++g) {
          const std::vector<std::size_t> labels = TS::crf_face_labeling(p, model.label_count, adjacency, grid[g]);
          const std::vector<std::size_t> segments = TS::label_connected_components(labels, s.features.adjacency);
          error[g] += TS::mean_rand_index_error(segments, references) / double(shapes.size());
        }
        if (!model.features.quiet)
          std::cerr << "toposig train: fold " << out + 1 << "/" << shapes.size() << " done (" << seconds_since(start)
                    << " s)\n";
      }
      std::size_t best = 0;
      for (std::size_t g = 1; g < grid.size(); ++g)
        if (error[g] < error[best]) best = g;
      model.smoothness = grid[best];
      if (!model.features.quiet) {
        std::cerr << "toposig train: smoothness";
        for (std::size_t g = 0; g < grid.size(); ++g) std::cerr << ' ' << grid[g] << ":" << error[g];
        std::cerr << " -> " << model.smoothness << '\n';
      }
    }
    std::vector<const Training_shape*> all;
    for (const Training_shape& s : shapes) all.push_back(&s);
    model.payload = train_xgboost(all, model.label_count, xgb);
  }
  if (!model.features.quiet) std::cerr << "toposig train: trained in " << seconds_since(start) << " s\n";
  write_model(o.output, model);
  return 0;
}

} // namespace

Command add_train_command(CLI::App& toposig)
{
  CLI::App* app = add_command(
      toposig, "train", "trains a face labeler from meshes and their per-face labels",
      "LABELS: one whole number from 0 to 1023 per line and face, in the face order of MESH, as the .lab files "
      "of the Princeton benchmark.  forest (default): a random forest (XGBoost's random-forest mode) gives label "
      "probabilities from the classical features plus the signature (or the classical ones alone with "
      "--without-signature); `label` then smooths them with a CRF whose weight is chosen here by "
      "leave-one-shape-out on the training meshes (the weight of the grid with the lowest mean Rand index "
      "error).  xgboost: the same with gradient-boosted trees instead of the forest.  knn: the paper's baseline, "
      "the majority label of the 100 nearest training faces in signature space, no smoothing.");
  auto o = std::make_shared<Train_options>();
  app->add_option("MESH LABELS", o->files, "pairs of a mesh and its label file")->type_name("");
  add_value(app, "-o,--output", o->output, "the model file (records labels, features and options)")
      ->type_name("MODEL")
      ->required();
  add_value(app, "--classifier", o->classifier, "forest (a random forest), xgboost (boosted trees) or knn")
      ->check(one_of({"forest", "xgboost", "knn"}))
      ->capture_default_str()
      ->type_name("C");
  o->knn_metric_option = add_value(app, "--knn-metric", o->knn_metric,
                                   "knn only: chebyshev (the infinity norm, as in the paper) or euclidean")
                             ->check(one_of({"chebyshev", "euclidean"}))
                             ->capture_default_str()
                             ->type_name("M");
  o->features.add_to(app);
  add_integer(app, "--samples-per-shape", o->samples_per_shape, 1, 100000000,
              "training faces drawn per mesh, at random with a fixed seed (all faces when fewer)")
      ->type_name("N");
  o->trees_option = add_integer(app, "--trees", o->trees, 1, 10000,
                                "forest only: trees per label (of depth 12, each on 63 % of the faces and "
                                "sqrt(features) features per split; the leave-one-out models: half, at least 10, "
                                "at most T)")
                        ->type_name("T");
  o->rounds_option = add_integer(app, "--rounds", o->rounds, 1, 100000,
                                 "xgboost only: boosting rounds (the leave-one-out models: half, at least 10, at "
                                 "most R)")
                         ->type_name("R");
  o->smoothness_option =
      add_non_negative(app, "--smoothness", o->smoothness, "the CRF weight, instead of choosing it", false)
          ->type_name("L");
  o->grid_option = add_value(app, "--smoothness-grid", o->grid,
                             "the weights tried (with one training shape: 0, unless --smoothness is given)")
                       ->type_name("L1,...")
                       ->capture_default_str()
                       ->excludes(o->smoothness_option);
  add_value(app, "--segmentations", o->segmentations,
            "choose the CRF weight against the segmentations of the training meshes instead of their label "
            "segments: for MESH = .../NAME.off, the files DIR/NAME.seg and DIR/NAME_*.seg (one segment id per "
            "face and line, the Princeton benchmark's human segmentations); every training mesh needs one")
      ->type_name("DIR")
      ->excludes(o->smoothness_option);
  return {app, [o] { return run_train(*o); }};
}

} // namespace toposig
