// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef TOPOSIG_MPI_SESSION_H
#define TOPOSIG_MPI_SESSION_H

// The MPI job this process belongs to: when the tool is built with MPI and
// started by mpirun; otherwise one process, rank 0 of 1.

#include "Chunk_runner.h"

#include <string>

namespace toposig {

class Mpi_session
{
  int m_rank = 0, m_size = 1;
  bool m_started = false;

public:
  static Mpi_session& instance();
  /// Starts MPI when this process was launched by an MPI launcher (its
  /// environment says so), so that a plain run needs no MPI runtime.
  void start(int* argc, char*** argv);
  void finish();
  /// Ends the whole job after an error on this rank (the message is printed first).
  [[noreturn]] void abort(int status);
  int rank() const { return m_rank; }
  int size() const { return m_size; }
  static bool built_with_mpi();
};

/// The chunks that `folder` lacks (all of them without a folder) shared among
/// the ranks: handed out in batches that shrink as the work runs out, so that
/// a slow rank does not hold the job; rank 0 computes too, keeps the folder
/// and fills `rows`. True on rank 0.
bool run_chunks_on_ranks(const Base_vertex_job& job, const Chunked_run& run, const std::string& label,
                         const Row_computation& compute, const Checkpoint_folder* folder,
                         std::vector<std::vector<double> >& rows);

} // namespace toposig

#endif // TOPOSIG_MPI_SESSION_H
