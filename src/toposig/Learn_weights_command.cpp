// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

// `toposig learn-weights`: the weights of match's probe functions, learned on
// training pairs whose correspondence is known.

#include "Commands.h"
#include "Matching_options.h"
#include "Progress.h"
#include "Text_input.h"

#include <CGAL/Topological_signatures_3/Shape_matching/probe_weight_learning.h>

#include <chrono>
#include <iostream>
#include <map>
#include <memory>
#include <set>

namespace toposig {

namespace TS = CGAL::Topological_signatures_3;

namespace {

struct Learn_weights_options
{
  std::vector<std::string> files;
  std::string output;
  double regularization = 0.02;
  Matching_options matching;
};

int run_learn_weights(Learn_weights_options& o)
{
  const auto start = std::chrono::steady_clock::now();
  const std::vector<std::string>& files = o.files;
  if (files.empty() || files.size() % 4 != 0)
    throw Usage_error("training pairs are given as SRC TGT SRC.vts TGT.vts, four files each (" +
                      std::to_string(files.size()) + " given; see --help)");
  o.matching.check();
  const Matching_options& p = o.matching;

  // Every mesh and ground-truth file is read and checked before the first
  // (costly) shape is prepared, so that a bad file fails at once.
  std::map<std::string, Mesh> meshes;
  for (std::size_t i = 0; i < files.size(); i += 4)
    for (std::size_t j = i; j < i + 2; ++j)
      if (!meshes.count(files[j])) meshes.emplace(files[j], read_matching_mesh(files[j], p));
  std::vector<TS::Matching_training_pair> pairs;
  for (std::size_t i = 0; i < files.size(); i += 4) {
    TS::Matching_training_pair pair;
    pair.source_points = read_vts(files[i + 2], meshes.at(files[i]).number_of_vertices());
    pair.target_points = read_vts(files[i + 3], meshes.at(files[i + 1]).number_of_vertices());
    if (pair.source_points.size() != pair.target_points.size())
      throw Usage_error("the ground-truth files " + files[i + 2] + " and " + files[i + 3] +
                        " have different numbers of points (" + std::to_string(pair.source_points.size()) + ", " +
                        std::to_string(pair.target_points.size()) + ")");
    // The functional map of a pair is fitted to its correspondences: fewer
    // distinct points than its size on either side leave it undetermined.
    for (const std::vector<std::size_t>* side : {&pair.source_points, &pair.target_points}) {
      const std::size_t distinct = std::set<std::size_t>(side->begin(), side->end()).size();
      if (distinct < static_cast<std::size_t>(p.functional_map_size))
        throw Usage_error("the ground truth " + files[i + (side == &pair.source_points ? 2 : 3)] + " gives " +
                          std::to_string(distinct) + (distinct == 1 ? " distinct vertex" : " distinct vertices") +
                          ", fewer than --fmap-size " + std::to_string(p.functional_map_size) +
                          " (the map would be undetermined)");
    }
    pairs.push_back(std::move(pair));
  }
  std::map<std::string, TS::Matching_shape> shapes;
  for (std::size_t i = 0; i < files.size(); i += 4)
    for (std::size_t j = i; j < i + 2; ++j)
      if (!shapes.count(files[j]))
        shapes.emplace(files[j], shape_of(files[j], meshes.at(files[j]), p, true, j == i ? "source" : "target"));
  for (std::size_t i = 0; i < files.size(); i += 4) {
    pairs[i / 4].source = &shapes.at(files[i]);
    pairs[i / 4].target = &shapes.at(files[i + 1]);
  }
  const auto learning = std::chrono::steady_clock::now();
  // A data error (rank-deficient correspondences, a degenerate pair) refuses
  // the input: it reaches main as std::invalid_argument, exit status 1.
  const TS::Probe_weight_learning_result result =
      TS::learn_probe_weights(pairs, named_parameters(p).probe_weight_regularization(o.regularization));
  write_probe_weights(o.output, probe_layout(p), result.weights);
  if (!p.quiet)
    std::cout << pairs.size() << " training pairs, " << result.weights.size() << " weights: objective "
              << result.initial_loss << " at unit weights, " << result.final_loss << " learned, "
              << result.iterations << " iterations in " << seconds_since(learning) << " s; total "
              << seconds_since(start) << " s\n";
  return 0;
}

} // namespace

Command add_learn_weights_command(CLI::App& toposig)
{
  CLI::App* app =
      add_command(toposig, "learn-weights",
                  "the weights of match's probe functions, learned on pairs of meshes with a known "
                  "correspondence (TOSCA .vts)",
                  "Learns one weight per probe function of `toposig match` (the HKS, WKS and signature columns) from "
                  "training pairs of meshes whose correspondence is known at some points (SRC.vts, TGT.vts: 1-based "
                  "vertex ids, point k of one file corresponding to point k of the other, as in TOSCA): the weights "
                  "for which the functional maps estimated from the weighted probes (descriptor preservation and "
                  "Laplacian commutativity) come closest, in the Frobenius norm, to the true functional maps of the "
                  "pairs (Corman, Ovsjanikov, Chambolle 2014, with one weight per probe), with a penalty R sum_j (ln "
                  "w_j^2)^2 that keeps them near 1; then rescaled so that their squares have mean 1.  W is for "
                  "`toposig match --probe-weights W`.");
  auto o = std::make_shared<Learn_weights_options>();
  app->add_option("SRC TGT SRC.vts TGT.vts", o->files, "the training pairs, four files each")->type_name("");
  add_value(app, "-o,--output", o->output, "the weights file")->type_name("W")->required();
  o->matching.add_to(app, false);
  add_non_negative(app, "--regularization", o->regularization, "the penalty on the log-weights")->type_name("R");
  return {app, [o] { return run_learn_weights(*o); }};
}

} // namespace toposig
