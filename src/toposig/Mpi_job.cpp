// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#include "Mpi_job.h"

#include <cstdlib>
#include <iostream>

#ifdef TOPOSIG_WITH_MPI
#include <mpi.h>
#endif

namespace toposig {

Mpi_job& Mpi_job::instance()
{
  static Mpi_job job;
  return job;
}

void Mpi_job::start(int* argc, char*** argv)
{
#ifdef TOPOSIG_WITH_MPI
  // Open MPI's, MPICH's and Slurm's launchers set these.
  const char* launched[] = {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK", "PMI_RANK"};
  bool under_launcher = false;
  for (const char* name : launched) under_launcher = under_launcher || std::getenv(name) != nullptr;
  if (!under_launcher) return;
  // One thread at a time calls MPI: a rank's main thread, or the computing
  // thread that completes a chunk, under a lock.
  int provided = 0;
  MPI_Init_thread(argc, argv, MPI_THREAD_SERIALIZED, &provided);
  m_started = true;
  if (provided < MPI_THREAD_SERIALIZED) {
    std::cerr << "toposig: this MPI does not let threads call it one at a time (MPI_THREAD_SERIALIZED)\n";
    abort(1);
  }
  MPI_Comm_rank(MPI_COMM_WORLD, &m_rank);
  MPI_Comm_size(MPI_COMM_WORLD, &m_size);
#else
  (void)argc;
  (void)argv;
#endif
}

void Mpi_job::finish()
{
#ifdef TOPOSIG_WITH_MPI
  if (m_started) MPI_Finalize();
  m_started = false;
#endif
}

void Mpi_job::abort(int status)
{
  std::cerr.flush();
#ifdef TOPOSIG_WITH_MPI
  if (m_started) MPI_Abort(MPI_COMM_WORLD, status);
#endif
  std::exit(status);
}

} // namespace toposig
