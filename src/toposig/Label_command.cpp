// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

// `toposig label`: the faces of a mesh labeled by a model of `toposig train`.

#include "Array_io.h"
#include "Commands.h"
#include "Feature_options_cli.h"
#include "Labeling_model.h"
#include "Mesh_io.h"
#include "Output_file.h"
#include "Text_input.h"
#include "Xgboost_classifier.h"

#include <CGAL/Topological_signatures_3/Segmentation/crf_face_labeling.h>
#include <CGAL/Topological_signatures_3/Segmentation/knn_face_labeling.h>

#include <memory>

namespace toposig {

namespace TS = CGAL::Topological_signatures_3;

namespace {

struct Label_options
{
  std::string model, mesh, output, cache, probabilities;
  double smoothness = 0;
  bool no_crf = false, quiet = false;
  long long threads = 0;
  CLI::Option *smoothness_option = nullptr, *probabilities_option = nullptr, *no_crf_option = nullptr;
};

int run_label(const Label_options& o)
{
  Labeling_model model = read_model(o.model);
  // Said before the (costly) features: a kNN model votes, with no CRF.
  if (model.classifier == "knn")
    for (const CLI::Option* option : {o.smoothness_option, o.probabilities_option, o.no_crf_option})
      if (option->count() > 0)
        throw Usage_error(option->get_name() + " is for the forest and xgboost classifiers: a knn model has no "
                                                "probabilities and no CRF");
  const std::string& path = o.mesh;
  const Mesh mesh = read_mesh(path);
  require_vertices_and_edges(mesh, path);
  Feature_options options = model.features;
  options.threads = static_cast<int>(o.threads);
  options.cache_dir = o.cache;
  options.quiet = o.quiet;
  if (face_feature_names(options) != model.feature_names)
    throw Usage_error(o.model + ": the model was trained on other features than this toposig computes "
                                           "(train it again with this version)");
  Output_file out(o.output);
  const Face_features features = compute_face_features(mesh, path, options);
  std::vector<std::size_t> labels;
  if (model.classifier == "knn") {
    const TS::Knn_index index(std::move(model.knn_rows), features.columns,
                              model.knn_metric == "chebyshev" ? TS::Knn_metric::chebyshev : TS::Knn_metric::euclidean);
    labels = TS::knn_labels(index, model.knn_labels, features.values, features.columns, model.neighbours);
  } else {
    const std::vector<double> p =
        xgboost_predict(model.payload, as_float(features.values), features.columns, model.label_count, options.threads);
    if (!o.probabilities.empty()) {
      Output_file probabilities(o.probabilities);
      write_npy(probabilities.stream(), p, model.label_count);
      probabilities.commit();
    }
    const double smoothness =
        o.no_crf ? 0. : o.smoothness_option->count() > 0 ? o.smoothness : model.smoothness;
    labels = TS::crf_face_labeling(p, model.label_count, adjacency_of(features), smoothness);
  }
  for (std::size_t l : labels) out.stream() << l << '\n';
  out.commit();
  return 0;
}

} // namespace

Command add_label_command(CLI::App& toposig)
{
  CLI::App* app = add_command(toposig, "label", "labels the faces of a mesh with a trained model (CRF-smoothed)",
"Labels every face of MESH with MODEL (from toposig train): one label per line, in the face order, "
              "with the label indices of the training files.");
  auto o = std::make_shared<Label_options>();
  add_argument(app, "MODEL", o->model, "the model of toposig train");
  add_argument(app, "MESH", o->mesh, "the mesh to label");
  add_value(app, "-o,--output", o->output, "the label file")->type_name("LABELS")->required();
  add_value(app, "--cache", o->cache, "folder of cached features (see toposig features)")->type_name("DIR");
  o->smoothness_option =
      add_non_negative(app, "--smoothness", o->smoothness, "the CRF weight instead of the model's", false)
          ->type_name("L");
  o->no_crf_option = app->add_flag("--no-crf", o->no_crf, "the most probable label of each face, no smoothing")
                         ->excludes(o->smoothness_option);
  o->probabilities_option = add_value(app, "--probabilities", o->probabilities,
                                      "also write the classifier's probabilities (faces x labels, NPY)")
                                ->type_name("F");
  add_threads(app, o->threads);
  app->add_flag("--quiet", o->quiet, "no progress on standard error");
  return {app, [o] { return run_label(*o); }};
}

} // namespace toposig
