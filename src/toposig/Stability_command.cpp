// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

// `toposig stability`: the stability theorems checked on a mesh and a perturbed copy.

#include "Commands.h"
#include "Diagram_io.h"
#include "Mesh_io.h"
#include "Options.h"
#include "Output_file.h"
#include "Text_input.h"

#include <CGAL/Topological_signatures_3.h>
#include <CGAL/Topological_signatures_3/bottleneck_distance.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <limits>
#include <memory>
#include <random>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>
#endif

namespace toposig {

namespace TS = CGAL::Topological_signatures_3;

namespace {

double mean_edge_length(const Mesh& m)
{
  double sum = 0;
  for (auto e : m.edges())
    sum += std::sqrt(CGAL::squared_distance(m.point(m.source(m.halfedge(e))), m.point(m.target(m.halfedge(e)))));
  return m.number_of_edges() ? sum / m.number_of_edges() : 0;
}

Mesh noisy_copy(const Mesh& m, double size, unsigned long long seed)
{
  Mesh copy = m;
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> gauss(0, 1);
  std::uniform_real_distribution<double> uniform(0, 1);
  for (auto v : copy.vertices()) {
    double x = gauss(rng), y = gauss(rng), z = gauss(rng);
    const double norm = std::sqrt(x * x + y * y + z * z);
    const double length = size * uniform(rng) / (norm > 0 ? norm : 1);
    copy.point(v) = copy.point(v) + Kernel::Vector_3(x * length, y * length, z * length);
  }
  return copy;
}

TS::Persistence_diagram log_scaled(const TS::Persistence_diagram& d)
{
  TS::Persistence_diagram s = d;
  for (auto& p : s) {
    p.birth = std::log1p(p.birth);
    p.death = p.is_essential() ? p.death : std::log1p(p.death);
  }
  return s;
}


struct Stability_options
{
  Mesh_argument mesh;
  double noise = 0.05;
  long long seed = 1, dim = 10, threads = 0;
  std::string second, map, vertices, output;
  bool no_log = false;
};

int run_stability(const Stability_options& o)
{
  const std::string path = o.mesh.path();
  const Mesh mesh = read_mesh(path);
  const std::size_t n = mesh.number_of_vertices();
  require_vertices_and_edges(mesh, path);

  const double noise = o.noise;
  const unsigned long long seed = static_cast<unsigned long long>(o.seed);
  const std::size_t dim = static_cast<std::size_t>(o.dim);
  const bool use_log = !o.no_log;
  const std::size_t threads = static_cast<std::size_t>(o.threads);

  Mesh second;
  std::vector<std::size_t> map(n);
  for (std::size_t i = 0; i < n; ++i) map[i] = i;
  std::string description;
  if (!o.second.empty()) {
    second = read_mesh(o.second);
    require_vertices_and_edges(second, o.second);
    if (!o.map.empty()) map = read_vertex_map(o.map, n, second.number_of_vertices());
    else if (second.number_of_vertices() != n)
      throw Usage_error("the two meshes have different numbers of vertices: give --map");
    description = "second mesh " + o.second;
  } else {
    const double length = mean_edge_length(mesh);
    second = noisy_copy(mesh, noise * length, seed);
    description = "noise " + format_number(noise) + " x mean edge length " + format_number(length) + ", seed " +
                  std::to_string(seed);
  }

  std::vector<Mesh::Vertex_index> base, image;
  if (!o.vertices.empty()) {
    for (std::size_t i : parse_index_list(o.vertices, n, "--vertices"))
      base.push_back(Mesh::Vertex_index(static_cast<Mesh::size_type>(i)));
  } else {
    for (auto v : mesh.vertices()) base.push_back(v);
  }
  for (auto v : base) image.push_back(Mesh::Vertex_index(static_cast<Mesh::size_type>(map[v])));

  // One pass over the base vertices, in parallel: for each, the distances and
  // the diagram on both meshes from one shortest-path computation per mesh
  // (a pair of query objects per thread), the signatures, the bottleneck
  // distances and |f_x - g_x|_inf.  Results by base vertex, reduced in order
  // after: the output does not depend on the number of threads.
  // Opened before the computation: an unwritable path fails at once.
  Output_file rows(o.output);
  const bool write_rows = !o.output.empty();
  struct Measures
  {
    double db = 0, linf = 0, ratio_32 = 0, db_raw = 0, eps = 0, ratio_f = 0;
  };
  std::vector<Measures> measures(base.size());
  typedef TS::Base_vertex_persistence<Mesh> Query;
  struct Queries
  {
    Query first, second;
    std::vector<double> f, g;
  };
  const Queries prototype{Query(mesh), Query(second), {}, {}};
  const auto sig = TS::parameters::signature_dimension(dim).use_log_scaling(use_log);
  auto measure = [&](Queries& q, std::size_t k) {
    const TS::Persistence_diagram& d1 = q.first.diagram(base[k], q.f);
    const TS::Persistence_diagram& d2 = q.second.diagram(image[k], q.g);
    Measures& m = measures[k];
    std::vector<double> x, y;
    TS::signature_vector(d1, std::back_inserter(x), sig);
    TS::signature_vector(d2, std::back_inserter(y), sig);
    for (std::size_t c = 0; c < dim; ++c) m.linf = std::max(m.linf, std::abs(x[c] - y[c]));
    m.db_raw = TS::bottleneck_distance(d1, d2);
    m.db = use_log ? TS::bottleneck_distance(log_scaled(d1), log_scaled(d2)) : m.db_raw;
    m.ratio_32 = m.db > 0 ? m.linf / (2 * m.db) : (m.linf > 0 ? std::numeric_limits<double>::infinity() : 0);
    // |f_x - g_x|_inf over the matched vertices: the distortion seen from x.
    for (std::size_t i = 0; i < n; ++i) {
      const double a = q.f[i], b = q.g[map[i]];
      if (std::isinf(a) || std::isinf(b)) {
        if (a != b) m.eps = std::numeric_limits<double>::infinity();
      } else {
        m.eps = std::max(m.eps, std::abs(a - b));
      }
    }
    m.ratio_f = m.eps > 0 ? m.db_raw / m.eps : (m.db_raw > 0 ? std::numeric_limits<double>::infinity() : 0);
  };
#ifdef CGAL_LINKED_WITH_TBB
  if (threads != 1 && base.size() > 1) {
    tbb::enumerable_thread_specific<Queries> queries(prototype);
    tbb::task_arena arena(threads == 0 ? tbb::task_arena::automatic : static_cast<int>(threads));
    arena.execute([&] {
      tbb::parallel_for(tbb::blocked_range<std::size_t>(0, base.size(), 4),
                        [&](const tbb::blocked_range<std::size_t>& r) {
                          Queries& local = queries.local();
                          for (std::size_t k = r.begin(); k != r.end(); ++k) measure(local, k);
                        });
    });
  } else
#endif
  {
    Queries local = prototype;
    for (std::size_t k = 0; k < base.size(); ++k) measure(local, k);
  }

  if (write_rows)
    rows.stream() << "vertex,image,bottleneck_scaled,signature_linf,ratio_theorem_3_2,bottleneck_raw,function_linf,"
                     "ratio_function\n";
  double worst_32 = 0, worst_f = 0, sum_32 = 0, largest_db = 0;
  std::size_t worst_32_vertex = 0, worst_f_vertex = 0;
  for (std::size_t k = 0; k < base.size(); ++k) {
    const Measures& m = measures[k];
    sum_32 += m.ratio_32;
    largest_db = std::max(largest_db, m.db);
    if (m.ratio_32 > worst_32 || k == 0) { worst_32 = m.ratio_32; worst_32_vertex = base[k]; }
    if (m.ratio_f > worst_f || k == 0) { worst_f = m.ratio_f; worst_f_vertex = base[k]; }
    if (write_rows)
      rows.stream() << static_cast<std::size_t>(base[k]) << ',' << static_cast<std::size_t>(image[k]) << ','
                    << format_number(m.db) << ',' << format_number(m.linf) << ',' << format_number(m.ratio_32) << ','
                    << format_number(m.db_raw) << ',' << format_number(m.eps) << ',' << format_number(m.ratio_f)
                    << '\n';
  }
  if (write_rows) rows.commit();

  std::cout << "mesh " << path << " (" << n << " vertices), " << description << "\n"
            << "base vertices " << base.size() << ", D = " << dim << (use_log ? ", log scaling" : ", no scaling")
            << ", Dijkstra distances\n"
            << "Theorem 3.2   max |X - Y|_inf / (2 d_b) = " << format_number(worst_32) << " (vertex " << worst_32_vertex
            << "), mean " << format_number(sum_32 / base.size()) << ", largest d_b " << format_number(largest_db)
            << "\n"
            << "stability     max d_b / |f_x - g_x|_inf = " << format_number(worst_f) << " (vertex " << worst_f_vertex
            << ")\n";
  const double slack = 1 + 1e-12;
  if (worst_32 > slack || worst_f > slack) {
    std::cout << "VIOLATED: a ratio exceeds 1\n";
    return 3; // not 1 or 2, the statuses of the errors, so that a script tells them apart
  }
  std::cout << "both ratios <= 1: the signatures are as stable as the theorems say\n";
  return 0;
}

} // namespace

Command add_stability_command(CLI::App& toposig)
{
  CLI::App* app = add_command(
      toposig, "stability", "checks the stability theorems on a mesh and a perturbed copy",
      "For each base vertex x, with f_x and g_x its distance functions on the two meshes: Theorem 3.2, "
      "|X - Y|_inf / (2 d_b) <= 1, X and Y the signatures and d_b the bottleneck distance between the "
      "(log-scaled) diagrams they are built from; stability of persistence, d_b(raw diagrams) / |f_x - g_x|_inf "
      "<= 1, where |f_x - g_x|_inf bounds the metric distortion of the correspondence seen from x (Theorem 3.1 "
      "allows a factor 20).  Prints the largest ratios; exits with status 3 if one exceeds 1 (2: a wrong command "
      "line or a file that cannot be read or written; 1: input the computation refuses, or another error).");
  auto o = std::make_shared<Stability_options>();
  o->mesh.add_to(app);
  CLI::Option* noise = add_non_negative(app, "--noise", o->noise,
                                        "the copy moves each vertex by a random vector of length at most S times "
                                        "the mean edge length")
                           ->type_name("S");
  CLI::Option* seed = add_integer(app, "--seed", o->seed, 0, 1LL << 62, "seed of the noise")->type_name("N");
  CLI::Option* second = add_value(app, "--second", o->second, "compare with this mesh instead of a noisy copy")
                            ->type_name("MESH2")
                            ->excludes(noise)
                            ->excludes(seed);
  add_value(app, "--map", o->map,
            "with --second: line k is the 0-based vertex of MESH2 matched to vertex k of MESH (default: the same "
            "index)")
      ->type_name("FILE")
      ->needs(second);
  add_value(app, "--vertices", o->vertices, "base vertices, e.g. 0,5,10-20 (default: all)")->type_name("L");
  add_integer(app, "--dim", o->dim, 1, 100000, "signature dimension")->type_name("D");
  app->add_flag("--no-log", o->no_log, "raw distances instead of log(1 + t)");
  add_threads(app, o->threads);
  add_value(app, "-o,--output", o->output, "also write one CSV row per base vertex")->type_name("FILE");
  return {app, [o] { return run_stability(*o); }};
}

} // namespace toposig
