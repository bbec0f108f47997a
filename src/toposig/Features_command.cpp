// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

// `toposig features`: the per-face features of `train` and `label`, cached per mesh.

#include "Array_io.h"
#include "Commands.h"
#include "Feature_options_cli.h"
#include "Mesh_io.h"
#include "Output_file.h"
#include "Progress.h"
#include "Text_input.h"

#include <chrono>
#include <iostream>
#include <memory>

namespace toposig {

namespace {

struct Features_options
{
  std::vector<std::string> meshes;
  Feature_option_values features;
  std::string vertex_signatures, output;
  bool names = false;
};

int run_features(const Features_options& o)
{
  const Feature_run run = o.features.features();
  const std::vector<std::string> names = CGAL::Topological_signatures_3::face_feature_names(run.options);
  if (o.names) {
    for (const std::string& n : names) std::cout << n << '\n';
    if (o.meshes.empty()) return 0;
  }
  if (o.meshes.empty()) throw Usage_error("give at least one MESH (see --help)");
  if ((!o.output.empty() || !o.vertex_signatures.empty()) && o.meshes.size() != 1)
    throw Usage_error("-o and --vertex-signatures take one MESH");
  for (const std::string& path : o.meshes) {
    const Mesh mesh = read_mesh(path);
    require_vertices_and_edges(mesh, path);
    // Opened before the computation, so that a path that cannot be written fails at once.
    std::unique_ptr<Output_file> out;
    if (!o.output.empty()) out.reset(new Output_file(o.output));
    const auto start = std::chrono::steady_clock::now();
    const std::vector<std::vector<double> > rows = face_features_of(mesh, path, run, o.vertex_signatures);
    if (!run.quiet)
      std::cerr << path << ": " << mesh.number_of_faces() << " faces, " << names.size() << " features in "
                << seconds_since(start) << " s\n";
    if (out) {
      std::vector<const std::vector<double>*> pointers;
      for (const std::vector<double>& row : rows) pointers.push_back(&row);
      write_npy(out->stream(), pointers, names.size());
      out->commit();
    }
  }
  return 0;
}

} // namespace

Command add_features_command(CLI::App& toposig)
{
  CLI::App* app =
      add_command(toposig, "features", "the per-face features of train and label, cached per mesh",
                  "Computes the per-face features of `train` and `label` (and keeps them in the cache folder, where "
                  "those commands find them): the classical descriptors (shape diameter function, curvatures and PCA "
                  "at several scales, average geodesic distance, heat kernel signature) and the topological "
                  "signature of each face (mean of its vertices' signatures: eccentricity and D pair terms, raw "
                  "distances divided by the mean eccentricity of the mesh; by default each of these columns then "
                  "replaced by its area quantile on the mesh).  Triangle meshes only.");
  auto o = std::make_shared<Features_options>();
  app->add_option("MESH", o->meshes, "the meshes")->type_name("");
  o->features.add_to(app);
  add_value(app, "--vertex-signatures", o->vertex_signatures,
            "the vertex signatures computed earlier by `toposig signatures MESH --dim 21 --ecc --no-log -o "
            "F.npy` (one MESH only, default Dijkstra distances): checked for shape and range, 4 rows recomputed "
            "and compared, and with --cache stored in place of the computed ones for later runs")
      ->type_name("F")
      ->excludes("--without-signature");
  add_value(app, "-o,--output", o->output, "the feature matrix (faces x features, float64; one MESH only)")
      ->type_name("FILE.npy");
  app->add_flag("--names", o->names, "print the feature names, one per line");
  return {app, [o] { return run_features(*o); }};
}

} // namespace toposig
