// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef TOPOSIG_BASE_VERTEX_JOB_H
#define TOPOSIG_BASE_VERTEX_JOB_H

// What `signatures` and `diagrams` share: the mesh, the base vertices, the
// backend, the threads, the output and the progress.

#include "Checkpoint.h"
#include "Mesh_io.h"
#include "Options.h"
#include "Distance_backend_names.h"
#include "Progress.h"

#include <CGAL/Topological_signatures_3.h>

#include <functional>
#include <string>
#include <vector>

namespace toposig {

/// The options that choose the mesh, the base vertices and the backend.
struct Base_vertex_options
{
  Mesh_argument mesh;
  std::string vertices, vertices_file;
  long long sample = 0, seed = 0;
  std::string distance = "dijkstra";
  long long threads = 0;
  std::string output;
  bool quiet = false;
  CLI::Option* vertices_option = nullptr;
  CLI::Option* vertices_file_option = nullptr;
  CLI::Option* sample_option = nullptr;
  std::string checkpoint, chunks;
  long long chunk_size = 256;

  void add_to(CLI::App* app);
};

/// The mesh read and the base vertices chosen.
struct Base_vertex_job
{
  Mesh mesh;
  std::string mesh_path;
  std::vector<Mesh::Vertex_index> base_vertices;
  std::string distance;
  std::size_t threads = 0;
  std::string output;
  bool chosen_vertices = false; // --vertices, --vertices-file or --sample
  bool sampled = false;
  bool quiet = false;
  std::string checkpoint, share; // --checkpoint DIR, --chunks I/N
  std::size_t chunk_size = 256;

  explicit Base_vertex_job(const Base_vertex_options& options);

  /// Every vertex of `mesh` a base vertex (the page of view).
  Base_vertex_job(Mesh mesh, const std::string& distance, std::size_t threads, bool quiet);

  /// The job of a checkpoint's run (for merge): its mesh read again, which
  /// must not have changed, and its base vertices.
  Base_vertex_job(const Chunked_run& run, const std::string& output);

  /// Whether the base vertices go through chunks: with --checkpoint, or on several MPI ranks.
  bool in_chunks() const;
  /// Whether this process writes the output: not for a share (--chunks), nor on MPI ranks other than 0.
  bool writes_output() const;
  /// The run of `command` with the options that change its values, for the checkpoint's key.
  Chunked_run chunked_run(const std::string& command, const std::string& options) const;

  /// With -o FILE and chosen vertices, FILE.vertices.txt lists them, one per line.
  void write_vertex_ids() const;

  /// Calls `run(np)` with the named parameters of the base vertices and of the
  /// chosen backend, with progress on standard error (for more than 100 base
  /// vertices, unless --quiet) through the library's callback.
  template <typename Run>
  void run_with_progress(const std::string& label, Run run) const;

  /// Calls `run(np)` with the named parameters of `vertices` as base vertices
  /// and of the chosen backend, without progress (a chunk's).
  template <typename Run>
  void run_vertices(const std::vector<Mesh::Vertex_index>& vertices, Run run) const;
};

template <typename Run>
void Base_vertex_job::run_vertices(const std::vector<Mesh::Vertex_index>& vertices, Run run) const
{
  namespace TS = CGAL::Topological_signatures_3;
  auto np = TS::parameters::base_vertices(std::cref(vertices)).number_of_threads(threads);
  with_distance_backend(distance, [&](auto backend) { run(np.distance_backend(backend)); });
}

template <typename Run>
void Base_vertex_job::run_with_progress(const std::string& label, Run run) const
{
  // Small runs are over in a moment, and their output is often read with their
  // standard error (a terminal, a test): no progress for them.
  Progress progress(label, base_vertices.size(), !quiet && base_vertices.size() > 100);
  run_vertices(base_vertices, [&](const auto& np) {
    run(np.progress_callback([&progress](std::size_t done, std::size_t) {
      progress.update(done);
      return true;
    }));
  });
  progress.finish();
}

} // namespace toposig

#endif // TOPOSIG_BASE_VERTEX_JOB_H
