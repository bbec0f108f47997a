// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef TOPOSIG_MPI_JOB_H
#define TOPOSIG_MPI_JOB_H

// The MPI job this process belongs to: when the tool is built with MPI and
// started by mpirun; otherwise one process, rank 0 of 1.

namespace toposig {

class Mpi_job
{
  int m_rank = 0, m_size = 1;
  bool m_started = false;

public:
  static Mpi_job& instance();
  /// Starts MPI when this process was launched by an MPI launcher (its
  /// environment says so), so that a plain run needs no MPI runtime.
  void start(int* argc, char*** argv);
  void finish();
  /// Ends the whole job after an error on this rank (the message is printed first).
  [[noreturn]] void abort(int status);
  int rank() const { return m_rank; }
  int size() const { return m_size; }
};

} // namespace toposig

#endif // TOPOSIG_MPI_JOB_H
