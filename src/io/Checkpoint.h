// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef TOPOSIG_CHECKPOINT_H
#define TOPOSIG_CHECKPOINT_H

// The base vertices of a run cut into fixed chunks, and a checkpoint folder
// that keeps the finished ones: an interrupted run resumes, shares of the
// chunks computed apart are merged, and the ranks of an MPI job send them.

#include "Mesh_io.h"

#include <cstdint>
#include <string>
#include <vector>

namespace toposig {

/// The values of each base vertex of a chunk, in the chunk's order: a
/// signature, or a diagram's points as birth, death, birth, death, ...
using Chunk_rows = std::vector<std::vector<double> >;

/// What a run computes, and so which chunks it may take from a checkpoint:
/// those of a run with the same key (command, options, mesh, base vertices,
/// chunk size).
struct Chunked_run
{
  std::string command;                    // "signatures" or "diagrams"
  std::string options;                    // the options that change the values, as text
  std::string mesh_path;                  // where merge reads the mesh again
  std::string mesh_hash;                  // of its points and faces
  std::vector<std::size_t> base_vertices; // in output order
  std::size_t chunk_size = 0;
  bool chosen_vertices = false, sampled = false; // as Base_vertex_job says
  // Chunk k: the base vertices at positions chunk_order[chunk_offsets[k] .. chunk_offsets[k + 1]).
  std::vector<std::size_t> chunk_order, chunk_offsets;

  /// Cuts the base vertices into chunks: the groups of nearby base vertices
  /// that the library computes together, in order, a chunk closed at the first
  /// group boundary from `chunk_size` base vertices on. The chunks depend only
  /// on the mesh's edges, the base vertices, the chunk size and the library's
  /// group size (its lanes).
  void make_chunks(const Mesh& mesh);
  std::size_t chunk_count() const { return chunk_offsets.empty() ? 0 : chunk_offsets.size() - 1; }
  std::size_t chunk_length(std::size_t k) const { return chunk_offsets[k + 1] - chunk_offsets[k]; }
  /// The vertex of row i of chunk k.
  std::size_t chunk_vertex(std::size_t k, std::size_t i) const
  {
    return base_vertices[chunk_order[chunk_offsets[k] + i]];
  }
  std::vector<std::size_t> chunk_vertices(std::size_t k) const;
  std::string key() const;
};

/// The hash of a mesh's points (their bits) and faces: another file with the
/// same mesh has the same hash.
std::string mesh_hash(const Mesh& mesh);

/// A chunk as bytes: the run's key, its index, its vertices and rows, and a
/// checksum. The same bytes go to a checkpoint file and through MPI.
std::string encode_chunk(const std::string& key, std::size_t k, const std::vector<std::size_t>& vertices,
                         const Chunk_rows& rows);

/// The chunk index that encoded bytes announce (not checked: decode_chunk
/// checks), or SIZE_MAX for bytes too short to say.
std::size_t encoded_chunk_index(const std::string& bytes);

/// The run that the manifest of checkpoint folder `dir` names, without its
/// chunks (make_chunks() needs the mesh); throws Usage_error for a folder
/// without a manifest or with a damaged one.
Chunked_run read_checkpoint_run(const std::string& dir);

/// Reads the bytes of chunk `k` of `run`, whose key() is `key`; false when they
/// are not exactly that (another run's, another chunk, truncated, a bad
/// checksum, other vertices).
bool decode_chunk(const std::string& bytes, const Chunked_run& run, const std::string& key, std::size_t k,
                  Chunk_rows& rows);

/// A folder of finished chunks with a manifest that names the run.
class Checkpoint_folder
{
  std::string m_dir;
  Chunked_run m_run;
  std::string m_key;

public:
  /// Creates the folder and its manifest, or opens one of the same run;
  /// throws Usage_error for a folder of another run or an unwritable one.
  Checkpoint_folder(const std::string& dir, const Chunked_run& run);

  const Chunked_run& run() const { return m_run; }
  const std::string& key() const { return m_key; }
  std::string chunk_path(std::size_t k) const;

  /// Chunk `k`'s rows; false when it is missing or damaged (then recomputed).
  bool read_chunk(std::size_t k, Chunk_rows& rows) const;

  /// Writes chunk `k` under a temporary name, then renames it into place.
  void write_chunk(std::size_t k, const Chunk_rows& rows) const;
  void write_encoded_chunk(std::size_t k, const std::string& bytes) const;
};

/// `--chunks I/N`: the chunks of share I (1 to N) of `count`, every N-th from I - 1.
std::vector<std::size_t> share_of_chunks(const std::string& share, std::size_t count);

} // namespace toposig

#endif // TOPOSIG_CHECKPOINT_H
