// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#include "Base_vertex_job.h"
#include "Mpi_job.h"
#include "Output_file.h"
#include "Sampling.h"
#include "Text_input.h"

#include <filesystem>
#include <limits>
#include <utility>

namespace toposig {

void Base_vertex_options::add_to(CLI::App* app)
{
  mesh.add_to(app);
  vertices_option = add_value(app, "--vertices", vertices, "base vertices, e.g. 0,5,10-20 (default: all)")
                        ->type_name("L");
  vertices_file_option =
      add_value(app, "--vertices-file", vertices_file, "base vertices, one index per line, # comments")
          ->type_name("F")
          ->excludes(vertices_option);
  sample_option = add_integer(app, "--sample", sample, 1, std::numeric_limits<long long>::max(),
                              "K base vertices by farthest-point sampling in the --distance metric, from a "
                              "first vertex chosen by --seed; their ids go to FILE.vertices.txt with -o FILE")
                      ->type_name("K")
                      ->excludes(vertices_option)
                      ->excludes(vertices_file_option);
  sample_option->default_str("");
  add_integer(app, "--seed", seed, 0, std::numeric_limits<long long>::max(), "the seed of --sample")
      ->type_name("N")
      ->needs(sample_option);
  add_distance(app, distance, {"dijkstra", "exact", "heat", "boost-dijkstra"},
               "dijkstra (the graph distance on the edges), exact (polyhedral geodesics, slow), heat (the heat "
               "method, intrinsic Delaunay) or boost-dijkstra (the graph distance through Boost.Graph: the "
               "reference, same values as dijkstra, slower)");
  add_threads(app, threads);
  add_value(app, "-o,--output", output, "output file (default: standard output)")->type_name("FILE");
  app->add_flag("--quiet", quiet,
                "no progress on standard error (shown for more than 100 base vertices: a bar on a terminal, "
                "else a line every 10 % or 5 s)");
  CLI::Option* checkpoint_option =
      add_value(app, "--checkpoint", checkpoint,
                "keep each finished chunk of base vertices in DIR: the same command run again after a crash or a "
                "kill computes only the chunks missing")
          ->type_name("DIR");
  add_value(app, "--chunks", chunks,
            "compute only share I of N of the chunks into --checkpoint (job arrays; toposig merge writes the output)")
      ->type_name("I/N")
      ->needs(checkpoint_option);
  add_integer(app, "--chunk-size", chunk_size, 1, 1 << 30,
              "base vertices per chunk of --checkpoint, --chunks and MPI (default 256); the outputs do not depend "
              "on it")
      ->type_name("C");
}

Base_vertex_job::Base_vertex_job(const Base_vertex_options& options)
    : distance(options.distance), threads(static_cast<std::size_t>(options.threads)), output(options.output),
      quiet(options.quiet), checkpoint(options.checkpoint), share(options.chunks),
      chunk_size(static_cast<std::size_t>(options.chunk_size))
{
  if (!share.empty() && !output.empty())
    throw Usage_error("--chunks computes a share of the chunks into --checkpoint: no -o (toposig merge writes it)");
  if (!share.empty()) share_of_chunks(share, 0); // its form, before the mesh is read
  // Only rank 0 of an MPI job prints progress.
  if (Mpi_job::instance().rank() != 0) quiet = true;
  const std::string path = options.mesh.path();
  mesh_path = path;
  mesh = read_mesh(path);
  require_vertices_and_edges(mesh, path);
  sampled = options.sample_option->count() > 0;
  chosen_vertices = sampled || options.vertices_option->count() > 0 || options.vertices_file_option->count() > 0;
  if (sampled) {
    if (static_cast<unsigned long long>(options.sample) > mesh.number_of_vertices())
      throw Usage_error("--sample " + std::to_string(options.sample) + " is more than the " +
                        std::to_string(mesh.number_of_vertices()) + " vertices of the mesh");
    for (std::size_t i : farthest_point_sample(mesh, static_cast<std::size_t>(options.sample),
                                               static_cast<unsigned long long>(options.seed), distance))
      base_vertices.push_back(Mesh::Vertex_index(static_cast<Mesh::size_type>(i)));
  } else if (chosen_vertices) {
    const std::vector<std::size_t> indices =
        options.vertices_option->count() > 0
            ? parse_index_list(options.vertices, mesh.number_of_vertices(), "--vertices")
            : read_index_file(options.vertices_file, mesh.number_of_vertices());
    for (std::size_t i : indices) base_vertices.push_back(Mesh::Vertex_index(static_cast<Mesh::size_type>(i)));
  } else {
    for (auto v : mesh.vertices()) base_vertices.push_back(v);
  }
}

Base_vertex_job::Base_vertex_job(Mesh all, const std::string& backend, std::size_t thread_count, bool no_progress)
    : mesh(std::move(all)), distance(backend), threads(thread_count), quiet(no_progress)
{
  for (Mesh::Vertex_index v : mesh.vertices()) base_vertices.push_back(v);
}

Base_vertex_job::Base_vertex_job(const Chunked_run& run, const std::string& output_path)
    : output(output_path), chosen_vertices(run.chosen_vertices), sampled(run.sampled)
{
  mesh = read_mesh(run.mesh_path);
  if (mesh_hash(mesh) != run.mesh_hash)
    throw Usage_error(run.mesh_path + " changed since the checkpoint was made (its points or faces differ)");
  if (run.base_vertices.empty()) throw Usage_error("the checkpoint's manifest lists no base vertex");
  for (std::size_t i : run.base_vertices) {
    if (i >= mesh.number_of_vertices())
      throw Usage_error("the checkpoint's manifest lists vertex " + std::to_string(i) + ", not in " + run.mesh_path);
    base_vertices.push_back(Mesh::Vertex_index(static_cast<Mesh::size_type>(i)));
  }
}

bool Base_vertex_job::in_chunks() const { return !checkpoint.empty() || Mpi_job::instance().size() > 1; }

bool Base_vertex_job::writes_output() const { return share.empty() && Mpi_job::instance().rank() == 0; }

Chunked_run Base_vertex_job::chunked_run(const std::string& command, const std::string& options) const
{
  Chunked_run run;
  run.command = command;
  run.options = (options.empty() ? "" : options + " ") + "distance=" + distance;
  std::error_code error;
  run.mesh_path = std::filesystem::absolute(mesh_path, error).string();
  run.mesh_hash = mesh_hash(mesh);
  for (Mesh::Vertex_index v : base_vertices) run.base_vertices.push_back(static_cast<std::size_t>(v));
  run.chunk_size = chunk_size;
  run.chosen_vertices = chosen_vertices;
  run.sampled = sampled;
  run.make_chunks(mesh);
  return run;
}

void Base_vertex_job::write_vertex_ids() const
{
  Output_file ids(output + ".vertices.txt");
  for (Mesh::Vertex_index v : base_vertices) ids.stream() << static_cast<std::size_t>(v) << '\n';
  ids.commit();
}

} // namespace toposig
