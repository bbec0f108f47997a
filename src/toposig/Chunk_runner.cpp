// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#include "Chunk_runner.h"

#include "Base_vertex_job.h"
#include "Mpi_job.h"
#include "Progress.h"
#include "Text_input.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <iostream>
#include <limits>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
#include <unordered_map>

#ifdef TOPOSIG_WITH_MPI
#include <mpi.h>
#endif

namespace toposig {

namespace {

/// What every pass of a run needs.
struct Run_context
{
  const Base_vertex_job& job;
  const Chunked_run& run;
  const std::string& label;
  const Row_computation& compute;
};

/// The chunks under computation in this process: each base vertex computed
/// once, its row copied into every chunk slot that lists it; a chunk complete
/// goes to `finished` (from the thread that completed it, under the lock).
class Chunk_assembly
{
  std::vector<Chunk_rows> m_rows;
  std::vector<std::size_t> m_missing_rows;
  std::unordered_map<std::size_t, std::vector<std::pair<std::size_t, std::size_t> > > m_slots; // vertex: (chunk, row)
  std::vector<Mesh::Vertex_index> m_vertices;
  std::mutex m_lock;

public:
  Chunk_assembly(const Chunked_run& run, const std::vector<std::size_t>& chunks)
      : m_rows(run.chunk_count()), m_missing_rows(run.chunk_count(), 0)
  {
    for (std::size_t k : chunks) {
      m_rows[k].resize(run.chunk_length(k));
      m_missing_rows[k] = m_rows[k].size();
      for (std::size_t i = 0; i < run.chunk_length(k); ++i) {
        const std::size_t v = run.chunk_vertex(k, i);
        auto& slots = m_slots[v];
        if (slots.empty()) m_vertices.push_back(Mesh::Vertex_index(static_cast<Mesh::size_type>(v)));
        slots.emplace_back(k, i);
      }
    }
  }

  const std::vector<Mesh::Vertex_index>& vertices() const { return m_vertices; }

  template <typename Finished>
  void add(Mesh::Vertex_index v, std::vector<double>&& row, const Finished& finished)
  {
    std::lock_guard<std::mutex> guard(m_lock);
    for (const auto& slot : m_slots.at(static_cast<std::size_t>(v))) {
      m_rows[slot.first][slot.second] = row;
      if (--m_missing_rows[slot.first] == 0) {
        finished(slot.first, m_rows[slot.first]);
        Chunk_rows().swap(m_rows[slot.first]);
      }
    }
  }
};

void place(const Chunked_run& run, std::size_t k, Chunk_rows& chunk, std::vector<std::vector<double> >& rows)
{
  for (std::size_t i = 0; i < chunk.size(); ++i) rows[run.chunk_vertex(k, i)].swap(chunk[i]);
}

/// Thrown by the sink of a pass that another thread's failure cancelled.
struct Cancelled
{
};

std::size_t base_vertices_in(const Chunked_run& run, const std::vector<std::size_t>& chunks)
{
  std::size_t count = 0;
  for (std::size_t k : chunks) count += run.chunk_length(k);
  return count;
}

/// Computes `chunks` in this process (one pass of the library over their base
/// vertices), calling `finished(k, rows)` for each as soon as it is complete;
/// stops early, throwing Cancelled, once `cancel` is set.
template <typename Finished>
void compute_chunks(const Run_context& context, const std::vector<std::size_t>& chunks, bool show_progress,
                    const Finished& finished, const std::atomic<bool>* cancel = nullptr)
{
  if (chunks.empty()) return; // no pass: a backend's set-up can be costly
  const Chunked_run& run = context.run;
  Chunk_assembly assembly(run, chunks);
  const std::size_t total = base_vertices_in(run, chunks);
  Progress progress(context.label, total, show_progress && total > 100);
  std::size_t done = 0;
  context.compute(assembly.vertices(), [&](Mesh::Vertex_index v, std::vector<double>&& row) {
    if (cancel != nullptr && *cancel) throw Cancelled();
    assembly.add(v, std::move(row), [&](std::size_t k, Chunk_rows& rows) {
      done += rows.size(); // before `finished`, which may take the rows
      finished(k, rows);
      progress.update(done);
    });
  });
  progress.finish();
}

/// The chunks of `chunks` that `folder` keeps intact go to `rows` (when given);
/// returns the others.
std::vector<std::size_t> chunks_missing(const Checkpoint_folder* folder, const std::vector<std::size_t>& chunks,
                                        std::vector<std::vector<double> >* rows)
{
  std::vector<std::size_t> missing;
  for (std::size_t k : chunks) {
    Chunk_rows chunk;
    if (folder != nullptr && folder->read_chunk(k, chunk)) {
      if (rows != nullptr) place(folder->run(), k, chunk, *rows);
    } else {
      missing.push_back(k);
    }
  }
  return missing;
}

void say_chunks(const Run_context& context, const std::string& where, std::size_t chunks, std::size_t missing)
{
  if (context.job.quiet) return;
  std::cerr << context.label << ": " << chunks << " chunks" << where << " of about " << context.run.chunk_size
            << " base vertices, " << chunks - missing << " from the checkpoint, " << missing << " to compute\n";
}

std::vector<std::size_t> all_chunks(const Chunked_run& run)
{
  std::vector<std::size_t> chunks(run.chunk_count());
  for (std::size_t k = 0; k < chunks.size(); ++k) chunks[k] = k;
  return chunks;
}

std::string chunk_list(const std::vector<std::size_t>& chunks)
{
  std::string text;
  for (std::size_t i = 0; i < chunks.size() && i < 10; ++i) text += (i ? ", " : "") + std::to_string(chunks[i]);
  return chunks.size() > 10 ? text + ", ..." : text;
}

} // namespace

#ifdef TOPOSIG_WITH_MPI

namespace {

enum Tag { request_tag = 1, result_tag = 2, assign_tag = 3 };

/// The chunks to compute, handed out in batches that shrink as the work runs
/// out (guided self-scheduling): few passes of the library, each with its
/// set-up, and a balanced end.
class Chunk_dispenser
{
  const std::vector<std::size_t>& m_chunks;
  std::size_t m_next = 0, m_ranks;
  std::mutex m_lock;

public:
  Chunk_dispenser(const std::vector<std::size_t>& chunks, int ranks)
      : m_chunks(chunks), m_ranks(static_cast<std::size_t>(ranks))
  {
  }
  /// The next batch: [first, first + count) of the chunks; count 0 when none is left.
  std::pair<unsigned long long, unsigned long long> take()
  {
    std::lock_guard<std::mutex> guard(m_lock);
    const std::size_t left = m_chunks.size() - m_next;
    const std::size_t count = left == 0 ? 0 : std::max<std::size_t>(1, left / (2 * m_ranks));
    const std::size_t first = m_next;
    m_next += count;
    return {first, count};
  }
};

/// Sends bytes to rank 0 without waiting for it to take them; `requests` and
/// `buffers` keep what is on its way, which `MPI_Testsome` trims.
void send_chunk(std::string&& bytes, std::vector<MPI_Request>& requests,
                std::vector<std::unique_ptr<std::string> >& buffers)
{
  if (bytes.size() > static_cast<std::size_t>(std::numeric_limits<int>::max()))
    throw std::runtime_error("a chunk of " + std::to_string(bytes.size()) +
                             " bytes is too large for one MPI message: give a smaller --chunk-size");
  buffers.emplace_back(new std::string(std::move(bytes)));
  requests.emplace_back();
  MPI_Isend(buffers.back()->data(), static_cast<int>(buffers.back()->size()), MPI_BYTE, 0, result_tag,
            MPI_COMM_WORLD, &requests.back());
  // Frees the buffers of the chunks rank 0 has taken (and lets MPI progress).
  int done = 0;
  std::vector<int> indices(requests.size());
  MPI_Testsome(static_cast<int>(requests.size()), requests.data(), &done, indices.data(), MPI_STATUSES_IGNORE);
  if (done == MPI_UNDEFINED || done == 0) return;
  std::vector<bool> finished(requests.size(), false);
  for (int i = 0; i < done; ++i) finished[static_cast<std::size_t>(indices[static_cast<std::size_t>(i)])] = true;
  std::size_t kept = 0;
  for (std::size_t i = 0; i < requests.size(); ++i)
    if (!finished[i]) {
      requests[kept] = requests[i];
      buffers[kept] = std::move(buffers[i]);
      ++kept;
    }
  requests.resize(kept);
  buffers.resize(kept);
}

/// A rank other than 0: asks for a batch of chunks, computes it, sends each
/// chunk to rank 0 as soon as it is complete (from the thread that completed
/// it: the calls are serialized by the assembly's lock), until none is left.
void work_on_chunks(const Run_context& context, const std::string& key, const std::vector<std::size_t>& missing)
{
  std::vector<std::unique_ptr<std::string> > buffers;
  std::vector<MPI_Request> requests;
  for (;;) {
    MPI_Send(nullptr, 0, MPI_BYTE, 0, request_tag, MPI_COMM_WORLD);
    unsigned long long batch[2] = {0, 0};
    MPI_Recv(batch, 2, MPI_UNSIGNED_LONG_LONG, 0, assign_tag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    if (batch[1] == 0) break;
    const std::vector<std::size_t> chunks(missing.begin() + batch[0], missing.begin() + batch[0] + batch[1]);
    compute_chunks(context, chunks, false, [&](std::size_t k, const Chunk_rows& rows) {
      send_chunk(encode_chunk(key, k, context.run.chunk_vertices(k), rows), requests, buffers);
    });
    // The batch's chunks are on their way before the next request (which
    // arrives after them: MPI keeps the order of one sender's messages).
    MPI_Waitall(static_cast<int>(requests.size()), requests.data(), MPI_STATUSES_IGNORE);
    requests.clear();
    buffers.clear();
  }
}

/// The chunks that `folder` lacks (all of them without a folder) shared among
/// the ranks: handed out in batches that shrink as the work runs out, so that
/// a slow rank does not hold the job; rank 0 computes too, keeps the folder
/// and fills `rows`. True on rank 0.
bool run_chunks_on_ranks(const Base_vertex_job& job, const Chunked_run& run, const std::string& label,
                         const Row_computation& compute, const Checkpoint_folder* folder,
                         std::vector<std::vector<double> >& rows)
{
  const Mpi_job& mpi = Mpi_job::instance();
  const Run_context context{job, run, label, compute};
  if (!job.share.empty()) throw Usage_error("--chunks shares the chunks among separate runs: not under MPI");
  // Every rank read the same mesh and options: their keys must agree.
  const std::string key = run.key();
  char root_key[17] = {0};
  if (mpi.rank() == 0) key.copy(root_key, 16);
  MPI_Bcast(root_key, 17, MPI_CHAR, 0, MPI_COMM_WORLD);
  if (key != root_key)
    throw std::runtime_error("rank " + std::to_string(mpi.rank()) + " has another mesh, options or base vertices "
                             "than rank 0");

  // The chunks that the checkpoint lacks, as rank 0 found them, for every rank.
  std::vector<std::size_t> missing;
  if (mpi.rank() == 0) missing = chunks_missing(folder, all_chunks(run), &rows);
  unsigned long long count = missing.size();
  MPI_Bcast(&count, 1, MPI_UNSIGNED_LONG_LONG, 0, MPI_COMM_WORLD);
  std::vector<unsigned long long> list(missing.begin(), missing.end());
  list.resize(count);
  MPI_Bcast(list.data(), static_cast<int>(count), MPI_UNSIGNED_LONG_LONG, 0, MPI_COMM_WORLD);
  missing.assign(list.begin(), list.end());
  if (mpi.rank() != 0) {
    work_on_chunks(context, key, missing);
    return false;
  }

  // Rank 0: this thread alone calls MPI, serving the other ranks; another one
  // computes this rank's batches. A failure on either stops both at once.
  say_chunks(context, " on " + std::to_string(mpi.size()) + " ranks", run.chunk_count(), missing.size());
  Chunk_dispenser dispenser(missing, mpi.size());
  std::mutex lock; // the folder, the rows and the progress
  const std::size_t to_compute = base_vertices_in(run, missing);
  std::size_t done = 0;
  Progress progress(label, to_compute, !job.quiet && to_compute > 100);
  // A chunk complete: into the folder (its checked bytes when it came from a rank) and the rows.
  const auto keep = [&](std::size_t k, Chunk_rows& chunk, const std::string* bytes) {
    std::lock_guard<std::mutex> guard(lock);
    if (folder != nullptr) {
      if (bytes != nullptr)
        folder->write_encoded_chunk(k, *bytes);
      else
        folder->write_chunk(k, chunk);
    }
    done += chunk.size();
    place(run, k, chunk, rows);
    progress.update(done);
  };
  std::atomic<bool> cancel(false), own_failed(false);
  std::exception_ptr own_failure, service_failure;
  std::thread own([&] {
    try {
      for (auto batch = dispenser.take(); batch.second > 0 && !cancel; batch = dispenser.take())
        compute_chunks(context,
                       std::vector<std::size_t>(missing.begin() + batch.first,
                                                missing.begin() + batch.first + batch.second),
                       false, [&](std::size_t k, Chunk_rows& chunk) { keep(k, chunk, nullptr); }, &cancel);
    } catch (const Cancelled&) {
    } catch (...) {
      own_failure = std::current_exception();
      own_failed = true;
    }
  });
  int working = mpi.size() - 1;
  try {
    while (working > 0 && !own_failed) {
      int arrived = 0;
      MPI_Status status;
      MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &arrived, &status);
      if (!arrived) {
        // Polls without holding a core that this rank's own chunks need.
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
        continue;
      }
      int size = 0;
      MPI_Get_count(&status, MPI_BYTE, &size);
      std::string bytes(static_cast<std::size_t>(size), '\0');
      MPI_Recv(bytes.empty() ? nullptr : &bytes[0], size, MPI_BYTE, status.MPI_SOURCE, status.MPI_TAG,
               MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      if (status.MPI_TAG == result_tag) {
        const std::size_t k = encoded_chunk_index(bytes);
        Chunk_rows chunk;
        if (!decode_chunk(bytes, run, key, k, chunk))
          throw std::runtime_error("rank " + std::to_string(status.MPI_SOURCE) +
                                   " sent a chunk that rank 0 cannot read (damaged, or from another toposig)");
        keep(k, chunk, &bytes);
        continue;
      }
      const auto batch = dispenser.take();
      unsigned long long assignment[2] = {batch.first, batch.second};
      MPI_Send(assignment, 2, MPI_UNSIGNED_LONG_LONG, status.MPI_SOURCE, assign_tag, MPI_COMM_WORLD);
      if (batch.second == 0) --working;
    }
  } catch (...) {
    service_failure = std::current_exception();
    cancel = true;
  }
  if (own_failed) cancel = true;
  own.join();
  progress.finish();
  // The caller's error ends the job (MPI_Abort): the other ranks are not waited for.
  if (service_failure) std::rethrow_exception(service_failure);
  if (own_failure) std::rethrow_exception(own_failure);
  return true;
}

} // namespace

#else

namespace {

bool run_chunks_on_ranks(const Base_vertex_job&, const Chunked_run&, const std::string&, const Row_computation&,
                         const Checkpoint_folder*, std::vector<std::vector<double> >&)
{
  throw std::logic_error("this toposig was built without MPI");
}

} // namespace

#endif

void read_all_chunks(const Checkpoint_folder& folder, std::vector<std::vector<double> >& rows)
{
  const Chunked_run& run = folder.run();
  const std::vector<std::size_t> missing = chunks_missing(&folder, all_chunks(run), &rows);
  if (!missing.empty())
    throw Usage_error(std::to_string(missing.size()) + " of the " + std::to_string(run.chunk_count()) +
                      " chunks are missing or damaged (" + chunk_list(missing) +
                      "): compute them with --chunks I/N or the command with --checkpoint, then merge");
}

bool run_in_chunks(const Base_vertex_job& job, const Chunked_run& run, const std::string& label,
                   const Row_computation& compute, std::vector<std::vector<double> >& rows)
{
  const Mpi_job& mpi = Mpi_job::instance();
  std::optional<Checkpoint_folder> folder;
  if (!job.checkpoint.empty() && mpi.rank() == 0) folder.emplace(job.checkpoint, run);
  if (mpi.size() > 1) return run_chunks_on_ranks(job, run, label, compute, folder ? &*folder : nullptr, rows);

  // One process: the chunks of its share that the folder lacks.
  const Run_context context{job, run, label, compute};
  const std::vector<std::size_t> chunks =
      job.share.empty() ? all_chunks(run) : share_of_chunks(job.share, run.chunk_count());
  const bool writes_output = job.share.empty();
  const std::vector<std::size_t> missing = chunks_missing(&*folder, chunks, writes_output ? &rows : nullptr);
  say_chunks(context, job.share.empty() ? "" : " in share " + job.share, chunks.size(), missing.size());
  compute_chunks(context, missing, !job.quiet, [&](std::size_t k, Chunk_rows& chunk) {
    folder->write_chunk(k, chunk);
    if (writes_output) place(run, k, chunk, rows);
  });
  return writes_output;
}

} // namespace toposig
