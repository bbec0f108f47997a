// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

// `toposig merge`: the output of a run of `signatures` or `diagrams` from the
// chunks of its checkpoint folder, as that run would have written it.

#include "Base_vertex_job.h"
#include "Checkpoint.h"
#include "Chunk_runner.h"
#include "Commands.h"
#include "Options.h"
#include "Text_input.h"
#include "Vertex_outputs.h"

#include <limits>
#include <memory>

namespace toposig {

namespace TS = CGAL::Topological_signatures_3;

namespace {

struct Merge_options
{
  std::string dir, output, format, npy_prefix;
  long long color_by = 0;
  CLI::Option* color_by_option = nullptr;
  CLI::Option* format_option = nullptr;
  CLI::Option* npy_option = nullptr;
};

int run_merge(const Merge_options& o)
{
  Chunked_run run = read_checkpoint_run(o.dir);
  const bool signatures = run.command == "signatures";
  if (signatures && o.npy_option->count() > 0)
    throw Usage_error("--npy applies to a checkpoint of toposig diagrams; this one is of toposig signatures");
  if (!signatures && (o.format_option->count() > 0 || o.color_by_option->count() > 0))
    throw Usage_error("--format and --color-by apply to a checkpoint of toposig signatures; this one is of "
                      "toposig diagrams");
  const Base_vertex_job job(run, o.output);
  run.make_chunks(job.mesh);
  const Checkpoint_folder folder(o.dir, run);
  std::vector<std::vector<double> > rows(job.mesh.number_of_vertices());
  read_all_chunks(folder, rows);
  if (signatures) {
    const std::size_t dim = rows[job.base_vertices.front()].size();
    const std::string format = signature_format(o.format, o.output);
    check_signature_output(format, o.color_by_option->count() > 0, o.color_by, static_cast<long long>(dim),
                           o.output);
    Output_file output(job.output);
    write_signatures(job, rows, format, dim, static_cast<std::size_t>(o.color_by), output);
    return 0;
  }
  std::vector<TS::Persistence_diagram> diagrams(rows.size());
  for (Mesh::Vertex_index v : job.base_vertices) {
    diagrams[v] = diagram_of_row(rows[v]);
    std::vector<double>().swap(rows[v]); // the output once in memory
  }
  const bool npy = o.npy_option->count() > 0, text = !npy || !o.output.empty();
  std::unique_ptr<Output_file> output(text ? new Output_file(o.output) : nullptr);
  write_diagrams(job, diagrams, npy, o.npy_prefix, output.get());
  return 0;
}

} // namespace

Command add_merge_command(CLI::App& toposig)
{
  CLI::App* app = add_command(
      toposig, "merge", "the output of a signatures or diagrams run from its checkpoint folder",
      "Checks that every chunk of the checkpoint folder DIR (made by signatures or diagrams with --checkpoint, "
      "whole or in shares with --chunks I/N) is there and intact, reads the mesh again (it must not have "
      "changed), and writes the output that the run would have written, byte for byte: for signatures CSV, "
      "NPY or PLY (-o, --format, --color-by), for diagrams the text (-o) or --npy PREFIX.");
  auto o = std::make_shared<Merge_options>();
  app->add_option("DIR", o->dir, "the checkpoint folder")->required()->type_name("");
  add_value(app, "-o,--output", o->output, "output file (default: standard output)")->type_name("FILE");
  o->format_option = add_value(app, "--format", o->format, "signatures: csv, npy or ply (default: from the -o "
                                                            "extension, .npy or .ply, else csv)")
                         ->check(one_of({"csv", "npy", "ply"}))
                         ->type_name("F");
  o->color_by_option = add_integer(app, "--color-by", o->color_by, 0, std::numeric_limits<long long>::max(),
                                   "signatures: the component that colours the PLY")
                           ->type_name("K");
  o->npy_option = add_value(app, "--npy", o->npy_prefix, "diagrams: one NumPy file PREFIX<vertex>.npy per base vertex")
                      ->type_name("PREFIX");
  return {app, [o] { return run_merge(*o); }};
}

} // namespace toposig
