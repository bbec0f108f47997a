// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

// `toposig match`: a point-to-point map between two meshes by functional maps,
// with the signature among the probe functions.

#include "Commands.h"
#include "Matching_options.h"
#include "Output_file.h"
#include "Progress.h"
#include "Text_input.h"

#include <chrono>
#include <iostream>
#include <memory>
#include <vector>

namespace toposig {

namespace TS = CGAL::Topological_signatures_3;

namespace {

struct Match_options
{
  std::string source, target, output, initial_output, refine_map, probe_weights, candidates, candidate_maps;
  double warn_distortion = default_warning_distortion;
  Matching_options matching;
  CLI::Option *zoomout_start_option = nullptr, *zoomout_step_option = nullptr;
};

void write_map(Output_file& file, const TS::Point_to_point_map& map)
{
  for (std::size_t t : map) file.stream() << t << '\n';
  file.commit();
}

// One row per candidate: its name, its scores, whether it was chosen.
void write_candidates(Output_file& file, const TS::Matching_result& result)
{
  std::ostream& out = file.stream();
  out << "candidate,name,distortion,coverage,orthogonality,commutativity,chosen\n";
  out.precision(17);
  for (std::size_t i = 0; i < result.candidates.size(); ++i) {
    const TS::Matching_candidate& c = result.candidates[i];
    out << i << ",\"" << c.name << "\"," << c.quality.distortion << ',' << c.quality.coverage << ','
        << c.quality.orthogonality << ',' << c.quality.commutativity << ',' << (i == result.chosen ? 1 : 0) << '\n';
  }
  file.commit();
}

int run_match(Match_options& o)
{
  const auto start = std::chrono::steady_clock::now();
  Matching_options& p = o.matching;
  p.check();
  // The defaults are cut to a smaller basis by the library; given values are checked.
  for (const CLI::Option* option : {o.zoomout_start_option, o.zoomout_step_option})
    if (option->count() > 0 && (option == o.zoomout_start_option ? p.zoomout_start : p.zoomout_step) > p.basis_size)
      throw Usage_error(option->get_name() + " must be at most --basis-size " + std::to_string(p.basis_size));
  if (o.zoomout_start_option->count() > 0 && p.zoomout_start > p.functional_map_size)
    throw Usage_error("--zoomout-start " + std::to_string(p.zoomout_start) + " is above --fmap-size " +
                      std::to_string(p.functional_map_size) + ": ZoomOut starts from a block of the estimated map");
  const long long zoomout_begin = std::min(p.zoomout_start, p.functional_map_size);
  if (p.candidate_basis_size > 0 && (p.candidate_basis_size < zoomout_begin || p.candidate_basis_size > p.basis_size))
    throw Usage_error("--candidate-basis-size " + std::to_string(p.candidate_basis_size) +
                      " must be 0 or between the ZoomOut start (" + std::to_string(zoomout_begin) +
                      ") and --basis-size (" + std::to_string(p.basis_size) + ")");
  if (p.candidate_basis_size > 0 && p.no_zoomout)
    throw Usage_error("--candidate-basis-size stops the candidates' ZoomOut: it needs ZoomOut (not --no-zoomout)");
  if (!o.probe_weights.empty())
    p.probe_weights = read_probe_weights(o.probe_weights, probe_layout(p), probe_count(p));

  const Mesh source_mesh = read_matching_mesh(o.source, p), target_mesh = read_matching_mesh(o.target, p);
  // Opened before the computation: an unwritable path fails at once.
  Output_file map_file(o.output);
  std::unique_ptr<Output_file> initial_file;
  if (!o.initial_output.empty()) initial_file = std::make_unique<Output_file>(o.initial_output);
  std::unique_ptr<Output_file> candidates_file;
  if (!o.candidates.empty()) candidates_file = std::make_unique<Output_file>(o.candidates);
  // The number of candidates is known after the computation; there is always a
  // first one, whose file tells at once whether PREFIX can be written.
  std::vector<std::unique_ptr<Output_file>> candidate_files;
  if (!o.candidate_maps.empty()) candidate_files.push_back(std::make_unique<Output_file>(o.candidate_maps + "0.txt"));
  // A map to refine is read before the shapes are prepared, so that a bad file
  // fails at once; refining uses the bases only, not the signatures.
  const bool refine = !o.refine_map.empty();
  const TS::Point_to_point_map given =
      refine ? read_vertex_map(o.refine_map, source_mesh.number_of_vertices(), target_mesh.number_of_vertices())
             : TS::Point_to_point_map();
  const TS::Matching_shape source = shape_of(o.source, source_mesh, p, !refine, "source");
  const TS::Matching_shape target = shape_of(o.target, target_mesh, p, !refine, "target");
  const bool quiet = p.quiet;
  const auto matching = std::chrono::steady_clock::now();
  const TS::Matching_result result =
      refine ? TS::refine_point_to_point_map<Matching_concurrency_tag>(source, target, given, named_parameters(p))
             : TS::match_prepared_shapes<Matching_concurrency_tag>(source, target, named_parameters(p));
  if (!quiet) std::cout << "functional map and refinement in " << seconds_since(matching) << " s\n";
  const TS::Map_quality& q = result.quality;
  std::cout << "map quality: geodesic distortion " << q.distortion << ", coverage " << q.coverage
            << " (orthogonality " << q.orthogonality << ", commutativity " << q.commutativity << ")";
  if (result.candidates.size() > 1)
    std::cout << ", chosen among " << result.candidates.size() << " candidates: "
              << result.candidates[result.chosen].name;
  std::cout << '\n';
  if (q.distortion > o.warn_distortion)
    std::cerr << "warning: the map's geodesic distortion " << q.distortion << " is above " << o.warn_distortion
              << ": it may be wrong on a part of the shape (see --candidates)\n";
  // Every file opened before any is complete: one that cannot be written leaves none.
  if (!o.candidate_maps.empty())
    for (std::size_t i = 1; i < result.candidates.size(); ++i)
      candidate_files.push_back(std::make_unique<Output_file>(o.candidate_maps + std::to_string(i) + ".txt"));
  for (std::size_t i = 0; i < candidate_files.size(); ++i) write_map(*candidate_files[i], result.candidates[i].map);
  if (initial_file) write_map(*initial_file, result.initial);
  if (candidates_file) write_candidates(*candidates_file, result);
  write_map(map_file, result.final_map());
  if (!quiet) std::cout << "total " << seconds_since(start) << " s\n";
  return 0;
}

} // namespace

Command add_match_command(CLI::App& toposig)
{
  CLI::App* app =
      add_command(toposig, "match",
                  "a point-to-point map between two meshes (functional maps with the signature, HKS "
                  "and WKS as probe functions, ZoomOut)",
                  "Computes a point-to-point map from SOURCE to TARGET (triangle meshes) with a functional map: both "
                  "meshes are scaled to unit area; the probe functions are the heat and wave kernel signatures (every "
                  "4th of 100 times / energies) and the D components of the topological signature, each of unit L2 "
                  "norm; the map of size --fmap-size preserves them and commutes with the Laplace-Beltrami operators; "
                  "its point-to-point map is refined by spectral ICP (--icp N iterations) and ZoomOut (from "
                  "--zoomout-start up to --basis-size by --zoomout-step).  MAP: one line per source vertex, the "
                  "0-based index of its image on TARGET.  Timings go to standard output.");
  auto o = std::make_shared<Match_options>();
  add_argument(app, "SOURCE", o->source, "the source mesh");
  add_argument(app, "TARGET", o->target, "the target mesh");
  add_value(app, "-o,--output", o->output, "the refined map")->type_name("MAP")->required();
  add_value(app, "--initial-output", o->initial_output, "also the map before refinement (ICP and ZoomOut)")
      ->type_name("F");
  add_value(app, "--candidates", o->candidates,
            "also the candidate maps compared, one CSV row each: name, geodesic distortion, coverage, "
            "orthogonality and commutativity residuals, whether chosen")
      ->type_name("CSV");
  add_value(app, "--candidate-maps", o->candidate_maps,
            "also each candidate's map, in PREFIX0.txt, PREFIX1.txt, ... (the rows of --candidates)")
      ->type_name("PREFIX");
  app->add_flag("--single", o->matching.single_candidate,
                "one candidate only, the map of the options as given (no comparison)");
  add_integer(app, "--candidate-basis-size", o->matching.candidate_basis_size, 0, 1000,
              "the candidates' ZoomOut stops at K functions, they are compared there, and the chosen one's goes on "
              "to --basis-size: about half the time, a slightly less accurate choice (default 0: every candidate to "
              "--basis-size; no effect with --single)")
      ->type_name("K");
  add_non_negative(app, "--warn-distortion", o->warn_distortion,
                   "warn when the chosen map's geodesic distortion is above this")
      ->type_name("D");
  Matching_options& m = o->matching;
  m.add_to(app, true);
  CLI::Option* weights =
      add_value(app, "--probe-weights", o->probe_weights,
                "one weight per probe function, from learn-weights (learned with the same --signature-dim, and "
                "with or without the signature as here; the other options may differ from learn-weights'); "
                "default: all 1")
          ->type_name("W")
          ->excludes(m.signature_weight_option);
  add_integer(app, "--icp", m.icp_iterations, 0, 1000, "spectral ICP iterations before ZoomOut")->type_name("N");
  CLI::Option* no_zoomout = app->add_flag("--no-zoomout", m.no_zoomout, "no ZoomOut");
  o->zoomout_start_option = add_integer(app, "--zoomout-start", m.zoomout_start, 2, 1000,
                                        "ZoomOut starts from the K x K block, at most --fmap-size (default 20, or "
                                        "--fmap-size if smaller)")
                                ->type_name("K")
                                ->excludes(no_zoomout);
  o->zoomout_start_option->default_str("");
  o->zoomout_step_option =
      add_integer(app, "--zoomout-step", m.zoomout_step, 1, 1000, "ZoomOut step")->type_name("S")->excludes(no_zoomout);
  CLI::Option* refine = add_value(app, "--refine-map", o->refine_map,
                                  "no estimation: refine the map in file F (as written by match) from its "
                                  "functional map of size --fmap-size")
                            ->type_name("F")
                            ->excludes(weights);
  for (const char* estimation : {"--alpha", "--beta", "--signature-weight", "--signature-dim"})
    refine->excludes(estimation);
  return {app, [o] { return run_match(*o); }};
}

} // namespace toposig
