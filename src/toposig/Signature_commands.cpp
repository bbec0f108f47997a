// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

// `toposig signatures` and `toposig diagrams`.

#include "Array_writers.h"
#include "Command_line.h"
#include "Commands.h"
#include "Diagram_io.h"
#include "Mesh_io.h"
#include "Output_file.h"

#include <CGAL/Topological_signatures_3.h>

#include <cstdio>
#include <iostream>
#include <limits>

namespace toposig {

namespace TS = CGAL::Topological_signatures_3;

namespace {

const char* signatures_help =
    "usage: toposig signatures [MESH] [--dim D] [--vertices I,J,... | --vertices-file F] [--no-log] [--ecc]\n"
    "                          [--distance dijkstra|exact|heat|boost-dijkstra] [--threads N] [-o FILE]\n"
    "                          [--format csv|npy|ply] [--color-by K]\n"
    "\n"
    "Writes the topological signature of each base vertex.  CSV: a header\n"
    "`vertex,s0,...,s<D-1>`, then one row per base vertex (0-based index in the\n"
    "file's vertex order), 17 significant digits.  NPY: a float64 array of shape\n"
    "(base vertices, D), rows in the same order; with --vertices or --vertices-file,\n"
    "the base vertex ids go to FILE.vertices.txt, one per line.  PLY (binary): the\n"
    "whole mesh with vertex properties s0..s<D-1> (nan off the base vertices) and\n"
    "red/green/blue from a viridis ramp of component K over the base vertices.\n"
    "\n"
    "  MESH            OFF, OBJ, PLY or STL file (default: the mesh carried with the package)\n"
    "  --dim D         number of components (default 10)\n"
    "  --vertices L    base vertices, e.g. 0,5,10-20 (default: all)\n"
    "  --vertices-file F  base vertices, one index per line, # comments\n"
    "  --no-log        raw distances instead of the log(1 + t) scaling\n"
    "  --ecc           first component: the (scaled) eccentricity; counts in D\n"
    "  --distance B    dijkstra (graph distance, default), exact (polyhedral\n"
    "                  geodesics, slow), heat (heat method, intrinsic Delaunay), or\n"
    "                  boost-dijkstra (the graph distance through Boost.Graph: the\n"
    "                  reference, same values as dijkstra, slower)\n"
    "  --threads N     number of threads (default 0: all cores); the output does\n"
    "                  not depend on it\n"
    "  -o FILE         output file (default: standard output, CSV only)\n"
    "  --format F      csv, npy or ply (default: from the -o extension, .npy or\n"
    "                  .ply, else csv)\n"
    "  --color-by K    the component that colours the PLY (default 0)\n";

const char* diagrams_help =
    "usage: toposig diagrams [MESH] [--vertices I,J,... | --vertices-file F] [--distance dijkstra|exact|heat|boost-dijkstra]\n"
    "                        [--threads N] [-o FILE]\n"
    "\n"
    "Writes the persistence diagram of each base vertex, one line per point:\n"
    "`vertex birth death`, in raw distance units (no scaling), 17 significant\n"
    "digits; the essential point (eccentricity, inf) last for each vertex.\n"
    "\n"
    "  MESH            OFF, OBJ, PLY or STL file (default: the mesh carried with the package)\n"
    "  --vertices L    base vertices, e.g. 0,5,10-20 (default: all)\n"
    "  --vertices-file F  base vertices, one index per line, # comments\n"
    "  --distance B    dijkstra (default), exact, heat or boost-dijkstra\n"
    "  --threads N     number of threads (default 0: all cores)\n"
    "  -o FILE         output file (default: standard output)\n";

struct Job
{
  Mesh mesh;
  std::vector<Mesh::Vertex_index> base_vertices;
  std::string distance = "dijkstra";
  std::size_t threads = 0;
  std::string output;
  bool chosen_vertices = false; // --vertices or --vertices-file
};

Job prepare(const Command_line& cl)
{
  Job job;
  const std::string path = mesh_path_argument(cl);
  job.mesh = read_mesh(path);
  if (job.mesh.number_of_vertices() == 0) throw Usage_error("the mesh " + path + " has no vertex");
  job.distance = cl.value("--distance", "dijkstra");
  if (job.distance != "dijkstra" && job.distance != "exact" && job.distance != "heat" &&
      job.distance != "boost-dijkstra")
    throw Usage_error("--distance must be dijkstra, exact, heat or boost-dijkstra, not \"" + job.distance + "\"");
  job.threads = static_cast<std::size_t>(cl.integer("--threads", 0, 0, 1024));
  if (cl.has("--vertices") && cl.has("--vertices-file"))
    throw Usage_error("--vertices and --vertices-file both given: use one");
  job.chosen_vertices = cl.has("--vertices") || cl.has("--vertices-file");
  if (job.chosen_vertices) {
    const std::vector<std::size_t> indices =
        cl.has("--vertices") ? parse_index_list(cl.value("--vertices", ""), job.mesh.number_of_vertices(), "--vertices")
                             : read_index_file(cl.value("--vertices-file", ""), job.mesh.number_of_vertices());
    for (std::size_t i : indices) job.base_vertices.push_back(Mesh::Vertex_index(static_cast<Mesh::size_type>(i)));
  } else {
    for (auto v : job.mesh.vertices()) job.base_vertices.push_back(v);
  }
  job.output = cl.value("-o", "");
  return job;
}

/// Calls `run(np)` with the named parameters of the chosen backend.
template <typename Run>
void with_backend(const Job& job, Run run)
{
  auto np = TS::parameters::base_vertices(job.base_vertices).number_of_threads(job.threads);
  if (job.distance == "boost-dijkstra")
    run(np.distance_backend(TS::Boost_dijkstra_distance()));
  else if (job.distance == "exact")
    run(np.distance_backend(TS::Exact_geodesic_distance()));
  else if (job.distance == "heat")
    run(np.distance_backend(TS::Heat_method_distance<>()));
  else
    run(np.distance_backend(TS::Dijkstra_distance()));
}

} // namespace

int run_signatures(const std::vector<std::string>& args)
{
  Command_line cl(args, {"--dim", "--vertices", "--vertices-file", "--distance", "--threads", "-o", "--format",
                         "--color-by"},
                  {"--no-log", "--ecc", "--help", "-h"});
  if (print_help_if_asked(cl, signatures_help)) return 0;
  const long long dim = cl.integer("--dim", static_cast<long long>(TS::default_signature_dimension), 1, 100000);
  const bool use_log = !cl.has("--no-log");
  const bool ecc = cl.has("--ecc");
  // The format and colour component are checked before the (long) computation.
  const std::string output_path = cl.value("-o", "");
  const bool to_stdout = output_path.empty() || output_path == "-";
  auto ends_with = [&](const std::string& suffix) {
    return output_path.size() >= suffix.size() &&
           output_path.compare(output_path.size() - suffix.size(), suffix.size(), suffix) == 0;
  };
  const std::string format = cl.value("--format", ends_with(".npy") ? "npy" : ends_with(".ply") ? "ply" : "csv");
  if (format != "csv" && format != "npy" && format != "ply")
    throw Usage_error("--format must be csv, npy or ply, not \"" + format + "\"");
  if (format != "csv" && to_stdout)
    throw Usage_error("--format " + format + " is binary and needs -o FILE (only csv goes to standard output)");
  if (cl.has("--color-by") && format != "ply") throw Usage_error("--color-by applies to --format ply only");
  const long long color_by = cl.integer("--color-by", 0, 0, std::numeric_limits<long long>::max());
  if (color_by >= dim)
    throw Usage_error("--color-by " + std::to_string(color_by) + " is out of range: the signatures have " +
                      std::to_string(dim) + " components, 0 to " + std::to_string(dim - 1));
  Job job = prepare(cl);

  // All signatures are computed (in parallel) before any is written: the output
  // is in the order of the base vertices whatever the threads do.
  std::vector<std::vector<double> > signatures(job.mesh.number_of_vertices());
  auto signature_map = boost::make_iterator_property_map(signatures.begin(), get(boost::vertex_index, job.mesh));
  with_backend(job, [&](const auto& np) {
    TS::compute_vertex_signatures<CGAL::Parallel_if_available_tag>(job.mesh, signature_map,
                                                      np.signature_dimension(static_cast<std::size_t>(dim))
                                                          .use_log_scaling(use_log)
                                                          .add_eccentricity_term(ecc));
  });

  if (format == "npy") {
    std::vector<const std::vector<double>*> rows;
    for (Mesh::Vertex_index v : job.base_vertices) rows.push_back(&signatures[v]);
    Output_file output(job.output);
    write_npy(output.stream(), rows, static_cast<std::size_t>(dim));
    if (job.chosen_vertices) {
      Output_file ids(job.output + ".vertices.txt");
      for (Mesh::Vertex_index v : job.base_vertices) ids.stream() << static_cast<std::size_t>(v) << '\n';
      ids.commit();
    }
    output.commit();
    return 0;
  }
  if (format == "ply") {
    Output_file output(job.output);
    write_ply(output.stream(), job.mesh, signatures, static_cast<std::size_t>(dim), static_cast<std::size_t>(color_by));
    output.commit();
    return 0;
  }

  Output_file output(job.output);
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
  output.commit();
  return 0;
}

int run_diagrams(const std::vector<std::string>& args)
{
  Command_line cl(args, {"--vertices", "--vertices-file", "--distance", "--threads", "-o"}, {"--help", "-h"});
  if (print_help_if_asked(cl, diagrams_help)) return 0;
  Job job = prepare(cl);
  std::vector<TS::Persistence_diagram> diagrams(job.mesh.number_of_vertices());
  auto diagram_map = boost::make_iterator_property_map(diagrams.begin(), get(boost::vertex_index, job.mesh));
  with_backend(job, [&](const auto& np) {
    TS::compute_vertex_persistence_diagrams<CGAL::Parallel_if_available_tag>(job.mesh, diagram_map, np);
  });

  Output_file output(job.output);
  std::ostream& out = output.stream();
  for (Mesh::Vertex_index v : job.base_vertices)
    for (const TS::Persistence_point& p : diagrams[v]) {
      out << static_cast<std::size_t>(v) << ' ';
      out << format_number(p.birth);
      out << ' ';
      out << format_number(p.death);
      out << '\n';
    }
  output.commit();
  return 0;
}

} // namespace toposig
