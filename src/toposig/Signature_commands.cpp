// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

// `toposig signatures` and `toposig diagrams`.

#include "Array_io.h"
#include "Command_line.h"
#include "Commands.h"
#include "Diagram_io.h"
#include "Mesh_io.h"
#include "Output_file.h"
#include "Progress.h"
#include "Sampling.h"

#include <cctype>
#include <CGAL/Topological_signatures_3.h>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <limits>

namespace toposig {

namespace TS = CGAL::Topological_signatures_3;

namespace {

// The options that choose the base vertices, common to both commands.
const std::string base_vertex_help =
    "  --vertices L    base vertices, e.g. 0,5,10-20 (default: all)\n"
    "  --vertices-file F  base vertices, one index per line, # comments\n"
    "  --sample K      K base vertices by farthest-point sampling in the --distance\n"
    "                  metric, from a first vertex chosen by --seed; their ids go to\n"
    "                  FILE.vertices.txt with -o FILE\n"
    "  --seed N        the seed of --sample (default 0)\n";

const std::string signatures_help = std::string(
    "usage: toposig signatures [MESH] [--dim D] [--vertices I,J,... | --vertices-file F | --sample K [--seed N]]\n"
    "                          [--no-log] [--ecc] [--ball-radius R | --relative-ball-radius r]\n"
    "                          [--distance dijkstra|exact|heat|boost-dijkstra] [--threads N]\n"
    "                          [-o FILE] [--format csv|npy|ply] [--color-by K] [--quiet]\n"
    "\n"
    "Writes the topological signature of each base vertex.  CSV: a header\n"
    "`vertex,s0,...,s<D-1>`, then one row per base vertex (0-based index in the\n"
    "file's vertex order), 17 significant digits.  NPY: a float64 array of shape\n"
    "(base vertices, D), rows in the same order; with --vertices, --vertices-file or\n"
    "--sample, the base vertex ids go to FILE.vertices.txt, one per line.  PLY\n"
    "(binary): the whole mesh with vertex properties s0..s<D-1> (nan off the base\n"
    "vertices) and red/green/blue from a viridis ramp of component K over the base\n"
    "vertices.\n"
    "\n"
    "  MESH            OFF, OBJ, PLY or STL file (default: the mesh carried with the package)\n"
    "  --dim D         number of components (default 10)\n")
    + base_vertex_help +
    "  --no-log        raw distances instead of the log(1 + t) scaling\n"
    "  --ecc           first component: the (scaled) eccentricity; counts in D\n"
    "  --ball-radius R local signatures: those of the geodesic balls of radius R\n"
    "                  (in the mesh's units), the vectors of the diagrams of\n"
    "                  min(f_x, R) (default: none, the whole mesh)\n"
    "  --relative-ball-radius r  the same with R = r times the mean eccentricity\n"
    "                  of the base vertices: with all vertices, the balls of\n"
    "                  toposig features --signature-radii r; every diagram is kept\n"
    "                  until the mean is known, as toposig diagrams keeps them\n"
    "  --distance B    dijkstra (graph distance, default), exact (polyhedral\n"
    "                  geodesics, slow), heat (heat method, intrinsic Delaunay), or\n"
    "                  boost-dijkstra (the graph distance through Boost.Graph: the\n"
    "                  reference, same values as dijkstra, slower)\n"
    "  --threads N     number of threads (default 0: all cores); the output does\n"
    "                  not depend on it\n"
    "  -o FILE         output file (default: standard output, CSV only)\n"
    "  --format F      csv, npy or ply (default: from the -o extension, .npy or\n"
    "                  .ply, else csv)\n"
    "  --color-by K    the component that colours the PLY (default 0)\n"
    "  --quiet         no progress on standard error (shown for more than 100\n"
    "                  base vertices: a bar on a terminal, else a line every 10 %)\n";

const std::string diagrams_help = std::string(
    "usage: toposig diagrams [MESH] [--vertices I,J,... | --vertices-file F | --sample K [--seed N]]\n"
    "                        [--distance dijkstra|exact|heat|boost-dijkstra] [--threads N] [-o FILE]\n"
    "                        [--npy PREFIX] [--quiet]\n"
    "\n"
    "Writes the persistence diagram of each base vertex, one line per point:\n"
    "`vertex birth death`, in raw distance units (no scaling), 17 significant\n"
    "digits; the essential point (eccentricity, inf) last for each vertex.  With\n"
    "--npy PREFIX, one NumPy file PREFIX<vertex>.npy per base vertex instead\n"
    "(float64, shape (points, 2), death inf for the essential point), and the text\n"
    "only with -o.\n"
    "\n"
    "  MESH            OFF, OBJ, PLY or STL file (default: the mesh carried with the package)\n")
    + base_vertex_help +
    "  --distance B    dijkstra (default), exact, heat or boost-dijkstra\n"
    "  --threads N     number of threads (default 0: all cores)\n"
    "  -o FILE         output file (default: standard output)\n"
    "  --quiet         no progress on standard error (shown for more than 100\n"
    "                  base vertices: a bar on a terminal, else a line every 10 %)\n";

struct Job
{
  Mesh mesh;
  std::vector<Mesh::Vertex_index> base_vertices;
  std::string distance = "dijkstra";
  std::size_t threads = 0;
  std::string output;
  bool chosen_vertices = false; // --vertices, --vertices-file or --sample
  bool quiet = false;
};

Job prepare(const Command_line& cl)
{
  Job job;
  const std::string path = mesh_path_argument(cl);
  job.mesh = read_mesh(path);
  require_vertices_and_edges(job.mesh, path);
  job.distance = distance_option(cl, {"dijkstra", "exact", "heat", "boost-dijkstra"});
  job.threads = static_cast<std::size_t>(cl.integer("--threads", 0, 0, 1024));
  if (cl.has("--vertices") && cl.has("--vertices-file"))
    throw Usage_error("--vertices and --vertices-file both given: use one");
  if (cl.has("--sample") && (cl.has("--vertices") || cl.has("--vertices-file")))
    throw Usage_error("--sample and --vertices or --vertices-file both given: use one");
  if (cl.has("--seed") && !cl.has("--sample")) throw Usage_error("--seed applies to --sample only");
  job.chosen_vertices = cl.has("--vertices") || cl.has("--vertices-file") || cl.has("--sample");
  job.quiet = cl.has("--quiet");
  if (cl.has("--sample")) {
    const long long k = cl.integer("--sample", 1, 1, std::numeric_limits<long long>::max());
    if (static_cast<unsigned long long>(k) > job.mesh.number_of_vertices())
      throw Usage_error("--sample " + std::to_string(k) + " is more than the " +
                        std::to_string(job.mesh.number_of_vertices()) + " vertices of the mesh");
    const long long seed = cl.integer("--seed", 0, 0, std::numeric_limits<long long>::max());
    for (std::size_t i : farthest_point_sample(job.mesh, static_cast<std::size_t>(k),
                                               static_cast<unsigned long long>(seed), job.distance))
      job.base_vertices.push_back(Mesh::Vertex_index(static_cast<Mesh::size_type>(i)));
  } else if (job.chosen_vertices) {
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

/// Calls `run(np)` with the named parameters of the chosen backend, for the base
/// vertices `chunk`.
template <typename Run>
void with_backend(const Job& job, const std::vector<Mesh::Vertex_index>& chunk, Run run)
{
  auto np = TS::parameters::base_vertices(chunk).number_of_threads(job.threads);
  if (job.distance == "boost-dijkstra")
    run(np.distance_backend(TS::Boost_dijkstra_distance()));
  else if (job.distance == "exact")
    run(np.distance_backend(TS::Exact_geodesic_distance()));
  else if (job.distance == "heat")
    run(np.distance_backend(TS::Heat_method_distance<>()));
  else
    run(np.distance_backend(TS::Dijkstra_distance()));
}

/// Calls `run(np)` over all the base vertices, in chunks when progress is
/// reported.  Each call rebuilds the distance backend: a few milliseconds for
/// Dijkstra, but a factorization for heat and a setup for exact, hence fewer
/// chunks for those.  The results of a vertex do not depend on its chunk.
template <typename Run>
void with_progress(const Job& job, const std::string& label, Run run)
{
  // Small runs are over in a moment, and their output is often read with their
  // standard error (a terminal, a test): no progress for them.
  Progress progress(label, job.base_vertices.size(), !job.quiet && job.base_vertices.size() > 100);
  if (!progress.enabled()) {
    with_backend(job, job.base_vertices, run);
    return;
  }
  const bool cheap_backend = job.distance == "dijkstra" || job.distance == "boost-dijkstra";
  const std::size_t chunks = cheap_backend ? 64 : 10;
  const std::size_t n = job.base_vertices.size();
  for (std::size_t c = 0; c < chunks; ++c) {
    const std::size_t first = n * c / chunks, last = n * (c + 1) / chunks;
    if (first == last) continue;
    const std::vector<Mesh::Vertex_index> chunk(job.base_vertices.begin() + first, job.base_vertices.begin() + last);
    with_backend(job, chunk, run);
    progress.advance(last - first);
  }
  progress.finish();
}

/// With -o FILE and sampled vertices, FILE.vertices.txt lists them, one per line.
void write_vertex_ids(const Job& job)
{
  Output_file ids(job.output + ".vertices.txt");
  for (Mesh::Vertex_index v : job.base_vertices) ids.stream() << static_cast<std::size_t>(v) << '\n';
  ids.commit();
}

} // namespace

int run_signatures(const std::vector<std::string>& args)
{
  Command_line cl(args, {"--dim", "--vertices", "--vertices-file", "--sample", "--seed", "--distance", "--threads",
                         "-o", "--format", "--color-by", "--ball-radius", "--relative-ball-radius"},
                  {"--no-log", "--ecc", "--quiet", "--help", "-h"});
  if (print_help_if_asked(cl, signatures_help.c_str())) return 0;
  if (cl.has("--ball-radius") && cl.has("--relative-ball-radius"))
    throw Usage_error("--ball-radius and --relative-ball-radius both given: use one");
  const double ball_radius = cl.non_negative_number("--ball-radius", std::numeric_limits<double>::infinity());
  const bool relative = cl.has("--relative-ball-radius");
  const double relative_radius = cl.non_negative_number("--relative-ball-radius", 0);
  const long long dim = cl.integer("--dim", static_cast<long long>(TS::default_signature_dimension), 1, 100000);
  const bool use_log = !cl.has("--no-log");
  const bool ecc = cl.has("--ecc");
  // The format and colour component are checked before the (long) computation.
  const std::string output_path = cl.value("-o", "");
  const bool to_stdout = output_path.empty() || output_path == "-";
  auto ends_with = [&](const std::string& suffix) { // in any case, as the mesh readers take extensions
    if (output_path.size() < suffix.size()) return false;
    for (std::size_t i = 0; i < suffix.size(); ++i)
      if (std::tolower(static_cast<unsigned char>(output_path[output_path.size() - suffix.size() + i])) != suffix[i])
        return false;
    return true;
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
  // Opened before the computation: an unwritable output fails at once, and an
  // interrupted run removes the temporary file.
  Output_file output(job.output);

  // All signatures are computed (in parallel) before any is written: the output
  // is in the order of the base vertices whatever the threads do.
  std::vector<std::vector<double> > signatures(job.mesh.number_of_vertices());
  auto signature_map = boost::make_iterator_property_map(signatures.begin(), get(boost::vertex_index, job.mesh));
  const auto with_vector_parameters = [&](const auto& np, double radius) {
    return np.signature_dimension(static_cast<std::size_t>(dim))
        .use_log_scaling(use_log)
        .add_eccentricity_term(ecc)
        .ball_radius(radius);
  };
  if (!relative) {
    with_progress(job, "toposig signatures", [&](const auto& np) {
      TS::compute_vertex_signatures<CGAL::Parallel_if_available_tag>(
          job.mesh, signature_map, with_vector_parameters(np, ball_radius));
    });
  } else {
    // The radius waits for the mean eccentricity, so every diagram is kept
    // (one pass over the distances, not two).
    std::vector<TS::Persistence_diagram> diagrams(job.mesh.number_of_vertices());
    auto diagram_map = boost::make_iterator_property_map(diagrams.begin(), get(boost::vertex_index, job.mesh));
    with_progress(job, "toposig signatures", [&](const auto& np) {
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
      TS::signature_vector(diagrams[v], std::back_inserter(signatures[v]),
                           with_vector_parameters(TS::parameters::default_values(), relative_radius * mean_eccentricity));
  }

  if (format == "npy") {
    std::vector<const std::vector<double>*> rows;
    for (Mesh::Vertex_index v : job.base_vertices) rows.push_back(&signatures[v]);
    write_npy(output.stream(), rows, static_cast<std::size_t>(dim));
    if (job.chosen_vertices) {
      write_vertex_ids(job);
    } else { // rows are then all the vertices: a list left by an earlier run would mislead
      std::error_code ignored;
      std::filesystem::remove(job.output + ".vertices.txt", ignored);
    }
    output.commit();
    return 0;
  }
  if (format == "ply") {
    write_ply(output.stream(), job.mesh, signatures, static_cast<std::size_t>(dim), static_cast<std::size_t>(color_by));
    if (cl.has("--sample")) write_vertex_ids(job);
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
  if (cl.has("--sample") && !to_stdout) write_vertex_ids(job);
  output.commit();
  return 0;
}

int run_diagrams(const std::vector<std::string>& args)
{
  Command_line cl(args,
                  {"--vertices", "--vertices-file", "--sample", "--seed", "--distance", "--threads", "-o", "--npy"},
                  {"--quiet", "--help", "-h"});
  if (print_help_if_asked(cl, diagrams_help.c_str())) return 0;
  Job job = prepare(cl);
  const std::string npy_prefix = cl.value("--npy", "");
  const bool text = !cl.has("--npy") || cl.has("-o");
  Output_file output(text ? job.output : std::string()); // before the computation, as for the signatures
  std::vector<TS::Persistence_diagram> diagrams(job.mesh.number_of_vertices());
  auto diagram_map = boost::make_iterator_property_map(diagrams.begin(), get(boost::vertex_index, job.mesh));
  with_progress(job, "toposig diagrams", [&](const auto& np) {
    TS::compute_vertex_persistence_diagrams<CGAL::Parallel_if_available_tag>(job.mesh, diagram_map, np);
  });

  // One NPY per base vertex on request: float64, shape (points, 2), inf as the
  // death of the essential point. A file that cannot be written removes those
  // written before it, so that a failed run leaves no partial set.
  if (cl.has("--npy")) {
    std::vector<std::string> written;
    try {
      for (Mesh::Vertex_index v : job.base_vertices) {
        std::vector<std::vector<double> > points;
        for (const TS::Persistence_point& p : diagrams[v]) points.push_back({p.birth, p.death});
        std::vector<const std::vector<double>*> rows;
        for (const auto& point : points) rows.push_back(&point);
        const std::string path = npy_prefix + std::to_string(static_cast<std::size_t>(v)) + ".npy";
        Output_file file(path);
        write_npy(file.stream(), rows, 2);
        file.commit();
        written.push_back(path);
      }
    } catch (...) {
      for (const std::string& path : written) std::remove(path.c_str());
      throw;
    }
  }
  if (!text) return 0;
  std::ostream& out = output.stream();
  for (Mesh::Vertex_index v : job.base_vertices)
    for (const TS::Persistence_point& p : diagrams[v]) {
      out << static_cast<std::size_t>(v) << ' ';
      out << format_number(p.birth);
      out << ' ';
      out << format_number(p.death);
      out << '\n';
    }
  if (cl.has("--sample") && !job.output.empty() && job.output != "-") write_vertex_ids(job);
  output.commit();
  return 0;
}

} // namespace toposig
