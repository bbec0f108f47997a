// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

// `toposig diagrams`: the persistence diagram of each base vertex.

#include "Array_io.h"
#include "Base_vertex_job.h"
#include "Commands.h"
#include "Diagram_io.h"
#include "Output_file.h"

#include <cstdio>
#include <memory>

namespace toposig {

namespace TS = CGAL::Topological_signatures_3;

namespace {

struct Diagrams_options
{
  Base_vertex_options base;
  std::string npy_prefix;
  CLI::Option* npy_option = nullptr;
};

int run_diagrams(const Diagrams_options& o)
{
  const Base_vertex_job job(o.base);
  const bool npy = o.npy_option->count() > 0;
  const bool text = !npy || !job.output.empty();
  Output_file output(text ? job.output : std::string()); // before the computation, as for the signatures
  std::vector<TS::Persistence_diagram> diagrams(job.mesh.number_of_vertices());
  auto diagram_map = boost::make_iterator_property_map(diagrams.begin(), get(boost::vertex_index, job.mesh));
  job.run_with_progress("toposig diagrams", [&](const auto& np) {
    TS::compute_vertex_persistence_diagrams<CGAL::Parallel_if_available_tag>(job.mesh, diagram_map, np);
  });

  // One NPY per base vertex on request: float64, shape (points, 2), inf as the
  // death of the essential point. A file that cannot be written removes those
  // written before it, so that a failed run leaves no partial set.
  if (npy) {
    std::vector<std::string> written;
    try {
      for (Mesh::Vertex_index v : job.base_vertices) {
        std::vector<std::vector<double> > points;
        for (const TS::Persistence_point& p : diagrams[v]) points.push_back({p.birth, p.death});
        std::vector<const std::vector<double>*> rows;
        for (const auto& point : points) rows.push_back(&point);
        const std::string path = o.npy_prefix + std::to_string(static_cast<std::size_t>(v)) + ".npy";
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
  if (job.sampled && !job.output.empty() && job.output != "-") job.write_vertex_ids();
  output.commit();
  return 0;
}

} // namespace

Command add_diagrams_command(CLI::App& toposig)
{
  CLI::App* app =
      add_command(toposig, "diagrams", "the persistence diagram of each base vertex",
                  "One line per point: `vertex birth death`, in raw distance units (no scaling), 17 significant "
                  "digits; the essential point (eccentricity, inf) last for each vertex.  With --npy PREFIX, one NumPy "
                  "file PREFIX<vertex>.npy per base vertex instead (float64, shape (points, 2), death inf for the "
                  "essential point), and the text only with -o.");
  auto o = std::make_shared<Diagrams_options>();
  o->base.add_to(app);
  o->npy_option = add_value(app, "--npy", o->npy_prefix, "one NumPy file PREFIX<vertex>.npy per base vertex")
                      ->type_name("PREFIX");
  return {app, [o] { return run_diagrams(*o); }};
}

} // namespace toposig
