// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

// `toposig evaluate-map`: geodesic errors of maps against a ground truth.

#include "Commands.h"
#include "Distance_backend_names.h"
#include "Matching_options.h"
#include "Output_file.h"
#include "Text_input.h"

#include <CGAL/Topological_signatures_3/Shape_matching/map_evaluation.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>

namespace toposig {

namespace TS = CGAL::Topological_signatures_3;

namespace {

struct Evaluate_map_options
{
  std::string source, target, sym, distance = "unfolded", curve;
  std::vector<std::string> maps, truth;
};

double mean(const std::vector<double>& v)
{
  double s = 0;
  for (double x : v) s += x;
  return v.empty() ? 0 : s / double(v.size());
}

int run_evaluate_map(const Evaluate_map_options& o)
{
  const Mesh source = read_mesh(o.source);
  const Mesh target = read_triangle_mesh(o.target);
  std::vector<TS::Point_to_point_map> maps;
  for (const std::string& path : o.maps)
    maps.push_back(read_vertex_map(path, source.number_of_vertices(), target.number_of_vertices()));
  const auto source_points = read_vts(o.truth[0], source.number_of_vertices());
  const auto target_points = read_vts(o.truth[1], target.number_of_vertices());
  std::vector<std::size_t> symmetric;
  if (!o.sym.empty()) symmetric = read_vts(o.sym, target.number_of_vertices());
  if (target_points.size() != source_points.size() || (!symmetric.empty() && symmetric.size() != source_points.size()))
    throw Usage_error("the ground-truth files have different numbers of points (" +
                      std::to_string(source_points.size()) + ", " + std::to_string(target_points.size()) +
                      (symmetric.empty() ? "" : ", " + std::to_string(symmetric.size())) + ")");
  const std::string& distance = o.distance;
  // Opened before the evaluation, so that a path that cannot be written fails
  // before any result is printed.
  std::unique_ptr<Output_file> curve_file;
  if (!o.curve.empty()) curve_file.reset(new Output_file(o.curve));
  std::vector<TS::Map_errors> errors;
  if (distance == "unfolded")
    errors = TS::evaluate_maps<Matching_concurrency_tag>(target, maps, source_points, target_points, symmetric);
  else
    errors = with_distance_backend(distance, [&](auto backend) {
      return TS::evaluate_maps<Matching_concurrency_tag>(target, maps, source_points, target_points, symmetric,
                                                         TS::parameters::distance_backend(backend));
    });
  std::vector<double> radii;
  for (int i = 0; i <= 100; ++i) radii.push_back(0.0025 * i);
  std::cout << "points: " << source_points.size() << '\n';
  std::vector<std::vector<double>> curves;
  for (std::size_t m = 0; m < maps.size(); ++m) {
    const auto strict = TS::cumulative_error_curve(errors[m].strict, {0.05, 0.1});
    const auto sym = TS::cumulative_error_curve(errors[m].symmetry_aware, {0.05, 0.1});
    std::printf("map %s: mean %.6g symmetry-aware %.6g; within 0.05: %.6g symmetry-aware %.6g; within 0.1: %.6g "
                "symmetry-aware %.6g\n",
                o.maps[m].c_str(), mean(errors[m].strict), mean(errors[m].symmetry_aware), strict[0],
                sym[0], strict[1], sym[1]);
    const std::size_t unreachable = static_cast<std::size_t>(
        std::count_if(errors[m].strict.begin(), errors[m].strict.end(), [](double e) { return std::isinf(e); }));
    if (unreachable > 0)
      std::printf("map %s: %zu of %zu points have their image on another component of TARGET (an infinite error)\n",
                  o.maps[m].c_str(), unreachable, errors[m].strict.size());
    curves.push_back(TS::cumulative_error_curve(errors[m].strict, radii));
    curves.push_back(TS::cumulative_error_curve(errors[m].symmetry_aware, radii));
  }
  std::cout.flush();
  if (curve_file) {
    Output_file& file = *curve_file;
    file.stream() << "r";
    for (std::size_t m = 0; m < maps.size(); ++m) file.stream() << ",strict" << m << ",sym" << m;
    file.stream() << '\n';
    for (std::size_t i = 0; i < radii.size(); ++i) {
      file.stream() << radii[i];
      for (const auto& c : curves) file.stream() << ',' << c[i];
      file.stream() << '\n';
    }
    file.commit();
  }
  return 0;
}

} // namespace

Command add_evaluate_map_command(CLI::App& toposig)
{
  CLI::App* app =
      add_command(toposig, "evaluate-map", "geodesic errors of a map against a ground truth (TOSCA .vts)",
                  "Geodesic errors of maps from SOURCE to TARGET (files as `match` writes them) at the ground-truth "
                  "points: point k of the truth files (1-based vertex ids, one per line, as in TOSCA's .vts) is source "
                  "vertex SRC[k], whose true image is TGT[k].  The error is the distance on TARGET (--distance) from "
                  "the image to TGT[k], divided by sqrt(area(TARGET)); with --sym, the symmetry-aware error is the "
                  "smaller of that and the distance to TGT.sym[k], the same point under the left-right symmetry.  "
                  "Prints, for each map, the mean error and the fractions of points within 0.05 and 0.1 (strict, "
                  "then symmetry-aware).");
  auto o = std::make_shared<Evaluate_map_options>();
  add_argument(app, "SOURCE", o->source, "the source mesh");
  add_argument(app, "TARGET", o->target, "the target mesh");
  add_argument(app, "MAP", o->maps, "the maps to evaluate");
  add_value(app, "--truth", o->truth, "the ground-truth files of SOURCE and TARGET")
      ->type_name("SRC.vts TGT.vts")
      ->expected(2)
      ->required();
  add_value(app, "--sym", o->sym, "the symmetric ground truth on TARGET")->type_name("F");
  add_distance(app, o->distance, {"unfolded", "dijkstra", "exact", "heat"},
               "unfolded (Dijkstra on the edges and on the diagonals of adjacent triangles unfolded flat: about "
               "5 % above exact), dijkstra (the edges only: about 12 % above exact), exact (polyhedral geodesics, "
               "about 1 s per true image on 5,000 vertices) or heat (heat method)")
      ->default_str("unfolded");
  add_value(app, "--curve", o->curve,
            "the cumulative curves, r from 0 to 0.25 by 0.0025: columns r, then strict and symmetry-aware "
            "fractions of each map")
      ->type_name("FILE.csv");
  return {app, [o] { return run_evaluate_map(*o); }};
}

} // namespace toposig
