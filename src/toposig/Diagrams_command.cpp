// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

// `toposig diagrams`: the persistence diagram of each base vertex.

#include "Base_vertex_job.h"
#include "Chunk_runner.h"
#include "Commands.h"
#include "Output_file.h"
#include "Vertex_outputs.h"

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
  // Before the computation, as for the signatures.
  std::unique_ptr<Output_file> output(text && job.writes_output() ? new Output_file(job.output) : nullptr);
  std::vector<TS::Persistence_diagram> diagrams(job.mesh.number_of_vertices());
  if (job.in_chunks()) {
    std::vector<std::vector<double> > rows(diagrams.size());
    const bool writes = run_diagrams_in_chunks(job, "diagrams", "", row_of_diagram, rows);
    if (!writes) return 0;
    for (Mesh::Vertex_index v : job.base_vertices) {
      diagrams[v] = diagram_of_row(rows[v]);
      std::vector<double>().swap(rows[v]); // the output once in memory
    }
  } else {
    auto diagram_map = boost::make_iterator_property_map(diagrams.begin(), get(boost::vertex_index, job.mesh));
    job.run_with_progress("toposig diagrams", [&](const auto& np) {
      TS::compute_vertex_persistence_diagrams<CGAL::Parallel_if_available_tag>(job.mesh, diagram_map, np);
    });
  }
  write_diagrams(job, diagrams, npy, o.npy_prefix, output.get());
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
