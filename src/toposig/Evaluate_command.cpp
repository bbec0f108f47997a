// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

// `toposig evaluate`: accuracy and Rand index error of a face labeling.

#include "Commands.h"
#include "Label_files.h"
#include "Mesh_io.h"
#include "Options.h"
#include "Text_input.h"

#include <CGAL/Topological_signatures_3/Segmentation/crf_face_labeling.h>
#include <CGAL/Topological_signatures_3/Segmentation/segmentation_evaluation.h>

#include <algorithm>
#include <iomanip>
#include <iostream>
#include <memory>

namespace toposig {

namespace TS = CGAL::Topological_signatures_3;

namespace {

struct Evaluate_options
{
  std::string mesh, labels, truth;
  std::vector<std::string> segmentations;
  CLI::Option* segmentations_option = nullptr;
};

int run_evaluate(const Evaluate_options& o)
{
  if (o.truth.empty() && o.segmentations_option->count() == 0)
    throw Usage_error("give --truth LABELS or --seg SEG ... to compare with");
  const Mesh mesh = read_mesh(o.mesh);
  const std::size_t nf = mesh.number_of_faces();
  if (nf == 0) throw Usage_error(o.mesh + ": the mesh has no faces");
  // The accuracy weighs the faces by their areas, which are those of triangles.
  if (!CGAL::is_triangle_mesh(mesh)) throw std::invalid_argument(o.mesh + ": evaluate needs a triangle mesh");
  const std::vector<std::size_t> labels = read_face_labels(o.labels, nf);
  const TS::Face_adjacency adjacency = TS::face_adjacency(mesh);
  const std::vector<std::size_t> segments = TS::label_connected_components(labels, adjacency.edges);
  std::cout << "faces " << nf << '\n'
            << "segments " << (*std::max_element(segments.begin(), segments.end()) + 1) << '\n';
  std::cout << std::setprecision(6);
  if (!o.truth.empty()) {
    const std::vector<std::size_t> truth = read_face_labels(o.truth, nf);
    std::cout << "accuracy " << TS::labeling_accuracy(labels, truth, adjacency.face_areas) << '\n';
    if (o.segmentations.empty())
      std::cout << "rand_index_error "
                << TS::rand_index_error(segments, TS::label_connected_components(truth, adjacency.edges)) << '\n';
  }
  if (!o.segmentations.empty()) {
    std::vector<std::vector<std::size_t> > references;
    for (const std::string& f : o.segmentations) references.push_back(read_face_segments(f, nf));
    std::cout << "rand_index_error " << TS::mean_rand_index_error(segments, references) << '\n'
              << "segmentations " << o.segmentations.size() << '\n';
  }
  return 0;
}

} // namespace

Command add_evaluate_command(CLI::App& toposig)
{
  CLI::App* app =
      add_command(toposig, "evaluate", "accuracy and Rand index error of a face labeling",
                  "`accuracy`, the area-weighted fraction of faces whose label is the --truth one; "
                  "`rand_index_error`, 1 - Rand index (Chen et al. 2009) between the segments of LABELS (connected "
                  "components of equal label) and each --seg segmentation (one segment id per face and line), their "
                  "mean; with --truth and no --seg, against the segments of the truth.");
  auto o = std::make_shared<Evaluate_options>();
  add_argument(app, "MESH", o->mesh, "the mesh");
  add_argument(app, "LABELS", o->labels, "its face labels");
  add_value(app, "--truth", o->truth, "the true labels")->type_name("LABELS");
  o->segmentations_option =
      add_value(app, "--seg", o->segmentations, "segmentations (every file after --seg, up to the next option)")
          ->type_name("SEG")
          ->check(CLI::Validator(
              // CLI11 takes the first value whatever it looks like: an option there means none was given.
              [](std::string& text) {
                return text.compare(0, 2, "--") == 0 ? "needs at least one segmentation file before " + text
                                                     : std::string();
              },
              ""));
  return {app, [o] { return run_evaluate(*o); }};
}

} // namespace toposig
