// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

// `toposig signatures`: the vector signature of each base vertex.

#include "Base_vertex_job.h"
#include "Chunk_runner.h"
#include "Commands.h"
#include "Diagram_io.h"
#include "Output_file.h"
#include "Text_input.h"
#include "Vertex_outputs.h"

#include <cctype>
#include <filesystem>
#include <iterator>
#include <limits>
#include <memory>

namespace toposig {

namespace TS = CGAL::Topological_signatures_3;

namespace {

struct Signatures_options
{
  Base_vertex_options base;
  long long dim = static_cast<long long>(TS::default_signature_dimension);
  bool no_log = false, ecc = false;
  double ball_radius = std::numeric_limits<double>::infinity(), relative_ball_radius = 0;
  CLI::Option* relative_option = nullptr;
  std::string format;
  long long color_by = 0;
  CLI::Option* color_by_option = nullptr;
};

int run_signatures(const Signatures_options& o)
{
  const long long dim = o.dim;
  // The format and colour component are checked before the (long) computation.
  const std::string format = signature_format(o.format, o.base.output);
  check_signature_output(format, o.color_by_option->count() > 0, o.color_by, dim, o.base.output);
  const Base_vertex_job job(o.base);
  if (job.in_chunks() && o.relative_option->count() > 0)
    throw Usage_error("--relative-ball-radius needs every diagram before any signature: not with --checkpoint, "
                      "--chunks or MPI");
  // Opened before the computation: an unwritable output fails at once, and an
  // interrupted run removes the temporary file.
  std::unique_ptr<Output_file> output(job.writes_output() ? new Output_file(job.output) : nullptr);

  // All signatures are computed (in parallel) before any is written: the output
  // is in the order of the base vertices whatever the threads do.
  std::vector<std::vector<double> > signatures(job.mesh.number_of_vertices());
  auto signature_map = boost::make_iterator_property_map(signatures.begin(), get(boost::vertex_index, job.mesh));
  const auto with_vector_parameters = [&](const auto& np, double radius) {
    return np.signature_dimension(static_cast<std::size_t>(dim))
        .use_log_scaling(!o.no_log)
        .add_eccentricity_term(o.ecc)
        .ball_radius(radius);
  };
  if (job.in_chunks()) {
    const std::string options = "dim=" + std::to_string(dim) + " log=" + (o.no_log ? "0" : "1") +
                                " ecc=" + (o.ecc ? "1" : "0") + " ball_radius=" + format_number(o.ball_radius);
    const auto vector_parameters = with_vector_parameters(TS::parameters::default_values(), o.ball_radius);
    const bool writes = run_diagrams_in_chunks(
        job, "signatures", options,
        [&](const TS::Persistence_diagram& d) {
          std::vector<double> row;
          TS::signature_vector(d, std::back_inserter(row), vector_parameters);
          return row;
        },
        signatures);
    if (!writes) return 0;
  } else if (o.relative_option->count() == 0) {
    job.run_with_progress("toposig signatures", [&](const auto& np) {
      TS::compute_vertex_signatures<CGAL::Parallel_if_available_tag>(job.mesh, signature_map,
                                                                     with_vector_parameters(np, o.ball_radius));
    });
  } else {
    // The radius waits for the mean eccentricity, so every diagram is kept
    // (one pass over the distances, not two).
    std::vector<TS::Persistence_diagram> diagrams(job.mesh.number_of_vertices());
    auto diagram_map = boost::make_iterator_property_map(diagrams.begin(), get(boost::vertex_index, job.mesh));
    job.run_with_progress("toposig signatures", [&](const auto& np) {
      TS::compute_vertex_persistence_diagrams<CGAL::Parallel_if_available_tag>(job.mesh, diagram_map, np);
    });
    // The eccentricity as the vectors define it (the largest essential birth),
    // summed as toposig features sums it, for the same R to the last bit.
    double mean_eccentricity = 0;
    for (Mesh::Vertex_index v : job.base_vertices) {
      double eccentricity = 0;
      TS::signature_vector(diagrams[v], &eccentricity,
                           TS::parameters::signature_dimension(1).use_log_scaling(false).add_eccentricity_term(true));
      mean_eccentricity += eccentricity / double(job.base_vertices.size());
    }
    for (Mesh::Vertex_index v : job.base_vertices)
      TS::signature_vector(
          diagrams[v], std::back_inserter(signatures[v]),
          with_vector_parameters(TS::parameters::default_values(), o.relative_ball_radius * mean_eccentricity));
  }
  write_signatures(job, signatures, format, static_cast<std::size_t>(dim), static_cast<std::size_t>(o.color_by),
                   *output);
  return 0;
}

} // namespace

Command add_signatures_command(CLI::App& toposig)
{
  CLI::App* app = add_command(
      toposig, "signatures", "the vector signature of each base vertex (CSV, NPY or PLY)",
      "CSV: a header `vertex,s0,...,s<D-1>`, then one row per base vertex (0-based index in the file's vertex "
      "order), 17 significant digits.  NPY: a float64 array of shape (base vertices, D), rows in the same order; "
      "with --vertices, --vertices-file or --sample, the base vertex ids go to FILE.vertices.txt, one per line.  "
      "PLY (binary): the whole mesh with vertex properties s0..s<D-1> (nan off the base vertices) and "
      "red/green/blue from a viridis ramp of component K over the base vertices.");
  auto o = std::make_shared<Signatures_options>();
  o->base.add_to(app);
  add_integer(app, "--dim", o->dim, 1, 100000, "number of components")->type_name("D");
  app->add_flag("--no-log", o->no_log, "raw distances instead of the log(1 + t) scaling");
  app->add_flag("--ecc", o->ecc, "first component: the (scaled) eccentricity; counts in D");
  CLI::Option* ball = add_non_negative(app, "--ball-radius", o->ball_radius,
                                       "local signatures: those of the geodesic balls of radius R (in the mesh's "
                                       "units), the vectors of the diagrams of min(f_x, R) (default: none, the "
                                       "whole mesh)",
                                       false)
                          ->type_name("R");
  o->relative_option = add_non_negative(app, "--relative-ball-radius", o->relative_ball_radius,
                                        "the same with R = r times the mean eccentricity of the base vertices: "
                                        "with all vertices, the balls of toposig features --signature-radii r; "
                                        "every diagram is kept until the mean is known",
                                        false)
                           ->type_name("r")
                           ->excludes(ball);
  add_value(app, "--format", o->format, "csv, npy or ply (default: from the -o extension, .npy or .ply, else csv)")
      ->check(one_of({"csv", "npy", "ply"}))
      ->type_name("F");
  o->color_by_option = add_integer(app, "--color-by", o->color_by, 0, std::numeric_limits<long long>::max(),
                                   "the component that colours the PLY")
                           ->type_name("K");
  return {app, [o] { return run_signatures(*o); }};
}

} // namespace toposig
