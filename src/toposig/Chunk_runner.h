// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef TOPOSIG_CHUNK_RUNNER_H
#define TOPOSIG_CHUNK_RUNNER_H

// `signatures` and `diagrams` in chunks: resumable from a checkpoint folder,
// a share of the chunks at a time (--chunks I/N), or handed out to the ranks
// of an MPI job. The values do not depend on how the chunks were computed.

#include "Base_vertex_job.h"
#include "Checkpoint.h"
#include "Mesh_io.h"

#include <functional>
#include <string>
#include <vector>

namespace toposig {

/// Receives the values of one base vertex; may be called from several threads at once.
using Row_sink = std::function<void(Mesh::Vertex_index, std::vector<double>&&)>;

/// Computes the values of each of `vertices` (distinct), giving them to the sink.
using Row_computation = std::function<void(const std::vector<Mesh::Vertex_index>& vertices, const Row_sink& sink)>;

/// Computes the rows of every base vertex of `job` through chunks, as the
/// options of the job ask (--checkpoint, --chunks, MPI); fills `rows`
/// (indexed by vertex) and returns true when this process writes the output,
/// false for a share (--chunks) or an MPI rank other than 0.
bool run_in_chunks(const Base_vertex_job& job, const Chunked_run& run, const std::string& label,
                   const Row_computation& compute, std::vector<std::vector<double> >& rows);

/// run_in_chunks() for `command` (with `options`, those that change the
/// values), each base vertex's row made by `row_of(diagram)`.
template <typename RowOf>
bool run_diagrams_in_chunks(const Base_vertex_job& job, const std::string& command, const std::string& options,
                            RowOf row_of, std::vector<std::vector<double> >& rows)
{
  namespace TS = CGAL::Topological_signatures_3;
  return run_in_chunks(
      job, job.chunked_run(command, options), "toposig " + command,
      [&](const std::vector<Mesh::Vertex_index>& vertices, const Row_sink& sink) {
        job.run_vertices(vertices, [&](const auto& np) {
          TS::visit_vertex_persistence_diagrams<CGAL::Parallel_if_available_tag>(
              job.mesh, [&](Mesh::Vertex_index v, const TS::Persistence_diagram& d) { sink(v, row_of(d)); }, np);
        });
      },
      rows);
}

/// Reads every chunk of a checkpoint folder into `rows` (indexed by vertex);
/// throws Usage_error naming the chunks missing or damaged.
void read_all_chunks(const Checkpoint_folder& folder, std::vector<std::vector<double> >& rows);

} // namespace toposig

#endif // TOPOSIG_CHUNK_RUNNER_H
