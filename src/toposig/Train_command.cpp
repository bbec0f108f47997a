// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

// `toposig train`: a face labeler trained on meshes and their per-face labels
// (the paper's Section 5.2, after Kalogerakis et al. 2010).

#include "Commands.h"
#include "Feature_options_cli.h"
#include "Label_files.h"
#include "Mesh_io.h"
#include "Progress.h"
#include "Text_input.h"

#include <CGAL/Topological_signatures_3/Segmentation/face_labeling.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>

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

int run_train(const Train_options& o)
{
  const std::vector<std::string>& files = o.files;
  if (files.empty() || files.size() % 2 != 0) throw Usage_error("give pairs of MESH LABELS (see --help)");
  const TS::Face_classifier classifier = TS::face_classifier_from_name(o.classifier);
  const bool knn = classifier == TS::Face_classifier::nearest_neighbours;
  if (o.rounds_option->count() > 0 && classifier != TS::Face_classifier::boosted_trees)
    throw Usage_error("--rounds is for --classifier xgboost (boosting rounds: the default forest takes --trees)");
  if (o.trees_option->count() > 0 && classifier != TS::Face_classifier::random_forest)
    throw Usage_error("--trees is for --classifier forest (the default)");
  Feature_run run = o.features.features();
  if (knn) {
    if (o.features.without_signature)
      throw Usage_error("the knn classifier works on the signature: no --without-signature");
    if (o.features.without_hks)
      throw Usage_error("--without-hks is for --classifier forest or xgboost (knn uses the signature alone)");
    run.options.with_hks = false;
    run.options.with_classical = false;
    if (o.smoothness_option->count() > 0 || o.grid_option->count() > 0 || !o.segmentations.empty())
      throw Usage_error("the knn classifier has no CRF smoothness");
  } else if (o.knn_metric_option->count() > 0) {
    throw Usage_error("--knn-metric is for --classifier knn");
  }
  const std::vector<double> grid = o.smoothness_option->count() > 0 ? std::vector<double>{o.smoothness}
                                                                    : parse_number_list(o.grid, "--smoothness-grid");
  const bool grid_given = o.grid_option->count() > 0;
  if ((grid_given || !o.segmentations.empty()) && files.size() == 2 && !knn)
    throw Usage_error(
        std::string(grid_given ? "--smoothness-grid" : "--segmentations") +
        " needs two training shapes or more (the weight is chosen by leaving one out); give --smoothness W for one");

  // Every mesh and label file is read and checked before the first (costly) features.
  const std::size_t count = files.size() / 2;
  std::vector<Mesh> meshes(count);
  std::vector<std::vector<std::size_t> > labels(count);
  std::vector<std::vector<std::vector<std::size_t> > > segmentations(count);
  for (std::size_t i = 0; i < count; ++i) {
    meshes[i] = read_mesh(files[2 * i]);
    require_vertices_and_edges(meshes[i], files[2 * i]);
    // One classifier output per label value: the values must be small.
    labels[i] = read_face_labels(files[2 * i + 1], meshes[i].number_of_faces(), TS::max_face_label_count - 1);
    if (!o.segmentations.empty())
      segmentations[i] = read_segmentations_of(files[2 * i], o.segmentations, meshes[i].number_of_faces());
  }
  TS::Face_labeling_training_set set(run.options);
  for (std::size_t i = 0; i < count; ++i) {
    const Mesh mesh = std::move(meshes[i]);
    const auto face_index = get(boost::face_index, mesh);
    std::vector<std::vector<double> > rows = face_features_of(mesh, files[2 * i], run);
    set.add_shape(mesh, boost::make_iterator_property_map(rows.begin(), face_index),
                  boost::make_iterator_property_map(labels[i].begin(), face_index),
                  TS::parameters::reference_segmentations(segmentations[i]));
  }
  const auto start = std::chrono::steady_clock::now();
  const auto fold_done = [&](std::size_t done, std::size_t total) {
    if (!run.quiet)
      std::cerr << "toposig train: fold " << done << "/" << total << " done (" << seconds_since(start) << " s)\n";
    return true;
  };
  const auto knn_metric = o.knn_metric == "chebyshev" ? TS::Knn_metric::chebyshev : TS::Knn_metric::euclidean;
  const auto parameters = TS::parameters::face_classifier(classifier)
                              .number_of_trees(static_cast<int>(o.trees))
                              .boosting_rounds(static_cast<int>(o.rounds))
                              .samples_per_shape(static_cast<std::size_t>(o.samples_per_shape))
                              .smoothness_grid(grid)
                              .knn_metric(knn_metric)
                              .number_of_threads(run.threads)
                              .progress_callback(fold_done);
  const TS::Face_labeling_model model = TS::train_face_labeling_model<CGAL::Parallel_if_available_tag>(set, parameters);
  if (!run.quiet && !model.smoothness_errors.empty()) {
    std::cerr << "toposig train: smoothness";
    for (const auto& [weight, error] : model.smoothness_errors) std::cerr << ' ' << weight << ":" << error;
    std::cerr << " -> " << model.smoothness << '\n';
  }
  if (!run.quiet) std::cerr << "toposig train: trained in " << seconds_since(start) << " s\n";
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
