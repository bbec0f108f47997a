// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

// `toposig signatures` and `toposig diagrams`.

#include "Command_line.h"
#include "Commands.h"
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
    "usage: toposig signatures [MESH] [--dim D] [--vertices I,J,...] [--no-log] [--ecc]\n"
    "                          [--distance dijkstra|exact|heat] [-o FILE]\n"
    "\n"
    "Writes the topological signature of each base vertex as CSV: a header\n"
    "`vertex,s0,...,s<D-1>`, then one row per base vertex (0-based index in the\n"
    "file's vertex order), 17 significant digits.\n"
    "\n"
    "  MESH            OFF, OBJ, PLY or STL file (default: the mesh carried with the package)\n"
    "  --dim D         number of components (default 10)\n"
    "  --vertices L    base vertices, e.g. 0,5,10-20 (default: all)\n"
    "  --no-log        raw distances instead of the log(1 + t) scaling\n"
    "  --ecc           first component: the (scaled) eccentricity; counts in D\n"
    "  --distance B    dijkstra (graph distance, default), exact (polyhedral\n"
    "                  geodesics, slow) or heat (heat method, intrinsic Delaunay)\n"
    "  -o FILE         output file (default: standard output)\n";

const char* diagrams_help =
    "usage: toposig diagrams [MESH] [--vertices I,J,...] [--distance dijkstra|exact|heat] [-o FILE]\n"
    "\n"
    "Writes the persistence diagram of each base vertex, one line per point:\n"
    "`vertex birth death`, in raw distance units (no scaling), 17 significant\n"
    "digits; the essential point (eccentricity, inf) last for each vertex.\n"
    "\n"
    "  MESH            OFF, OBJ, PLY or STL file (default: the mesh carried with the package)\n"
    "  --vertices L    base vertices, e.g. 0,5,10-20 (default: all)\n"
    "  --distance B    dijkstra (default), exact or heat\n"
    "  -o FILE         output file (default: standard output)\n";

struct Job
{
  Mesh mesh;
  std::vector<Mesh::Vertex_index> base_vertices;
  std::string distance = "dijkstra";
  std::string output;
};

Job prepare(const Command_line& cl)
{
  if (cl.positional().size() > 1) throw Usage_error("more than one mesh given (see --help)");
  Job job;
  const std::string path = cl.positional().empty() ? default_mesh_path() : cl.positional()[0];
  job.mesh = read_mesh(path);
  if (job.mesh.number_of_vertices() == 0) throw Usage_error("the mesh " + path + " has no vertex");
  job.distance = cl.value("--distance", "dijkstra");
  if (job.distance != "dijkstra" && job.distance != "exact" && job.distance != "heat")
    throw Usage_error("--distance must be dijkstra, exact or heat, not \"" + job.distance + "\"");
  if (cl.has("--vertices")) {
    for (std::size_t i : parse_index_list(cl.value("--vertices", ""), job.mesh.number_of_vertices(), "--vertices"))
      job.base_vertices.push_back(Mesh::Vertex_index(static_cast<Mesh::size_type>(i)));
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
  auto np = TS::parameters::base_vertices(job.base_vertices);
  if (job.distance == "exact")
    run(np.distance_backend(TS::Exact_geodesic_distance()));
  else if (job.distance == "heat")
    run(np.distance_backend(TS::Heat_method_distance<>()));
  else
    run(np.distance_backend(TS::Dijkstra_distance()));
}

void write_number(std::ostream& out, double x)
{
  if (x == std::numeric_limits<double>::infinity()) {
    out << "inf";
    return;
  }
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.17g", x);
  out << buffer;
}

} // namespace

int run_signatures(const std::vector<std::string>& args)
{
  Command_line cl(args, {"--dim", "--vertices", "--distance", "-o"}, {"--no-log", "--ecc", "--help", "-h"});
  if (cl.has("--help") || cl.has("-h")) {
    std::cout << signatures_help;
    return 0;
  }
  const long long dim = cl.integer("--dim", static_cast<long long>(TS::default_signature_dimension), 1, 100000);
  const bool use_log = !cl.has("--no-log");
  const bool ecc = cl.has("--ecc");
  Job job = prepare(cl);

  Output_file output(job.output);
  std::ostream& out = output.stream();
  out << "vertex";
  for (long long k = 0; k < dim; ++k) out << ",s" << k;
  out << '\n';
  with_backend(job, [&](const auto& np) {
    std::vector<double> signature;
    TS::visit_vertex_persistence_diagrams(job.mesh, [&](Mesh::Vertex_index v, const TS::Persistence_diagram& d) {
      signature.clear();
      TS::signature_vector(d, std::back_inserter(signature),
                           TS::parameters::signature_dimension(static_cast<std::size_t>(dim))
                               .use_log_scaling(use_log)
                               .add_eccentricity_term(ecc));
      out << static_cast<std::size_t>(v);
      for (double s : signature) {
        out << ',';
        write_number(out, s);
      }
      out << '\n';
    }, np);
  });
  output.commit();
  return 0;
}

int run_diagrams(const std::vector<std::string>& args)
{
  Command_line cl(args, {"--vertices", "--distance", "-o"}, {"--help", "-h"});
  if (cl.has("--help") || cl.has("-h")) {
    std::cout << diagrams_help;
    return 0;
  }
  Job job = prepare(cl);
  Output_file output(job.output);
  std::ostream& out = output.stream();
  with_backend(job, [&](const auto& np) {
    TS::visit_vertex_persistence_diagrams(job.mesh, [&](Mesh::Vertex_index v, const TS::Persistence_diagram& d) {
      for (const TS::Persistence_point& p : d) {
        out << static_cast<std::size_t>(v) << ' ';
        write_number(out, p.birth);
        out << ' ';
        write_number(out, p.death);
        out << '\n';
      }
    }, np);
  });
  output.commit();
  return 0;
}

} // namespace toposig
