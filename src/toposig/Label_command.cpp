// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

// `toposig label`: the faces of a mesh labeled by a model of `toposig train`.

#include "Array_io.h"
#include "Commands.h"
#include "Face_feature_files.h"
#include "Label_files.h"
#include "Mesh_io.h"
#include "Options.h"
#include "Output_file.h"
#include "Text_input.h"

#include <CGAL/Topological_signatures_3/Segmentation/face_labeling.h>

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
  const TS::Face_labeling_model model = read_model(o.model);
  // Said before the (costly) features: a kNN model votes, with no CRF.
  if (model.classifier == TS::Face_classifier::nearest_neighbours)
    for (const CLI::Option* option : {o.smoothness_option, o.probabilities_option, o.no_crf_option})
      if (option->count() > 0)
        throw Usage_error(option->get_name() + " is for the forest and xgboost classifiers: a knn model has no "
                                                "probabilities and no CRF");
  const Mesh mesh = read_mesh(o.mesh);
  require_vertices_and_edges(mesh, o.mesh);
  Feature_run run;
  run.options = model.features;
  run.threads = static_cast<int>(o.threads);
  run.cache_dir = o.cache;
  run.quiet = o.quiet;
  Output_file out(o.output);
  std::vector<std::vector<double> > rows = face_features_of(mesh, o.mesh, run);
  const auto face_index = get(boost::face_index, mesh);
  std::vector<std::size_t> labels(mesh.number_of_faces());
  std::vector<double> probabilities;
  const double smoothness = o.no_crf ? 0. : o.smoothness_option->count() > 0 ? o.smoothness : model.smoothness;
  TS::label_faces<CGAL::Parallel_if_available_tag>(model, mesh, boost::make_iterator_property_map(rows.begin(), face_index),
                  boost::make_iterator_property_map(labels.begin(), face_index),
                  TS::parameters::smoothness(smoothness).number_of_threads(run.threads).label_probabilities(
                      o.probabilities.empty() ? nullptr : &probabilities));
  if (!o.probabilities.empty()) {
    Output_file file(o.probabilities);
    write_npy(file.stream(), probabilities, model.label_count);
    file.commit();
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
