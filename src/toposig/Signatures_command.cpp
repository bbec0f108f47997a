// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

// `toposig signatures`: the vector signature of each base vertex.

#include "Array_io.h"
#include "Base_vertex_job.h"
#include "Commands.h"
#include "Diagram_io.h"
#include "Output_file.h"
#include "Text_input.h"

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

/// The format: --format, or from the extension of -o: .npy, .ply, else csv.
std::string output_format(const Signatures_options& o)
{
  if (!o.format.empty()) return o.format;
  return has_extension(o.base.output, ".npy") ? "npy" : has_extension(o.base.output, ".ply") ? "ply" : "csv";
}

int run_signatures(const Signatures_options& o)
{
  const long long dim = o.dim;
  // The format and colour component are checked before the (long) computation.
  const bool to_stdout = o.base.output.empty() || o.base.output == "-";
  const std::string format = output_format(o);
  if (format != "csv" && to_stdout)
    throw Usage_error("--format " + format + " is binary and needs -o FILE (only csv goes to standard output)");
  if (o.color_by_option->count() > 0 && format != "ply") throw Usage_error("--color-by applies to --format ply only");
  if (o.color_by >= dim)
    throw Usage_error("--color-by " + std::to_string(o.color_by) + " is out of range: the signatures have " +
                      std::to_string(dim) + " components, 0 to " + std::to_string(dim - 1));
  const Base_vertex_job job(o.base);
  // Opened before the computation: an unwritable output fails at once, and an
  // interrupted run removes the temporary file.
  Output_file output(job.output);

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
  if (o.relative_option->count() == 0) {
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

  if (format == "npy") {
    std::vector<const std::vector<double>*> rows;
    for (Mesh::Vertex_index v : job.base_vertices) rows.push_back(&signatures[v]);
    write_npy(output.stream(), rows, static_cast<std::size_t>(dim));
    if (job.chosen_vertices) {
      job.write_vertex_ids();
    } else { // rows are then all the vertices: a list left by an earlier run would mislead
      std::error_code ignored;
      std::filesystem::remove(job.output + ".vertices.txt", ignored);
    }
    output.commit();
    return 0;
  }
  if (format == "ply") {
    write_ply(output.stream(), job.mesh, signatures, static_cast<std::size_t>(dim),
              static_cast<std::size_t>(o.color_by));
    if (job.sampled) job.write_vertex_ids();
    output.commit();
    return 0;
  }

  std::ostream& out = output.stream();
  out << "vertex";
  for (long long k = 0; k < dim; ++k) out << ",s" << k;
  out << '\n';
  for (Mesh::Vertex_index v : job.base_vertices) {
    out << static_cast<std::size_t>(v);
    for (double x : signatures[v]) {
      out << ',';
      out << format_number(x);
    }
    out << '\n';
  }
  if (job.sampled && !to_stdout) job.write_vertex_ids();
  output.commit();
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
