// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#include "Checkpoint.h"

#include "Output_file.h"
#include "Page_data.h"
#include "Text_input.h"

#include <CGAL/Topological_signatures_3/internal/Compact_graph.h>
#include <CGAL/Topological_signatures_3/internal/Multi_source_dijkstra_solver.h>
#include <CGAL/Topological_signatures_3/internal/base_vertex_groups.h>
#include <CGAL/Topological_signatures_3/internal/fnv1a.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace toposig {

namespace fs = std::filesystem;
using CGAL::Topological_signatures_3::internal::fnv1a;
using CGAL::Topological_signatures_3::internal::fnv1a_hex;

namespace {

const char chunk_magic[] = "TSCHUNK1";
const char manifest_header[] = "toposig checkpoint 1";

/// Reads little-endian numbers from bytes, failing (not throwing) past the end.
class Byte_reader
{
  const std::string& m_bytes;
  std::size_t m_at = 0;

public:
  explicit Byte_reader(const std::string& bytes) : m_bytes(bytes) {}
  std::size_t position() const { return m_at; }
  bool uint64(std::uint64_t& x)
  {
    if (m_bytes.size() - m_at < 8) return false;
    x = 0;
    for (int i = 7; i >= 0; --i) x = (x << 8) | static_cast<unsigned char>(m_bytes[m_at + i]);
    m_at += 8;
    return true;
  }
  bool float64(double& x)
  {
    std::uint64_t bits;
    if (!uint64(bits)) return false;
    std::memcpy(&x, &bits, sizeof x);
    return true;
  }
};

/// A whole number of decimal digits only (no sign, no space), or false.
bool parse_count(const std::string& text, std::size_t& x)
{
  if (text.empty() || text.size() > 19 || text.find_first_not_of("0123456789") != std::string::npos) return false;
  x = static_cast<std::size_t>(std::stoull(text));
  return true;
}

std::string manifest_path(const std::string& dir) { return (fs::path(dir) / "manifest").string(); }

std::string manifest_text(const Chunked_run& run)
{
  std::ostringstream text;
  text << manifest_header << "\nkey " << run.key() << "\ncommand " << run.command << "\noptions " << run.options
       << "\nmesh " << run.mesh_path << "\nmesh_hash " << run.mesh_hash << "\nchunk_size " << run.chunk_size
       << "\nchosen_vertices " << run.chosen_vertices << "\nsampled " << run.sampled << "\nbase_vertices "
       << run.base_vertices.size() << '\n';
  for (std::size_t v : run.base_vertices) text << v << '\n';
  return text.str();
}

} // namespace

Chunked_run read_checkpoint_run(const std::string& dir)
{
  const std::string path = manifest_path(dir);
  std::ifstream in(path);
  if (!in) throw Usage_error(dir + " is not a checkpoint folder: it has no manifest");
  auto damaged = [&](const std::string& what) { return Usage_error(path + " is damaged: " + what); };
  std::string line, key;
  if (!std::getline(in, line) || line != manifest_header) throw damaged("not a toposig checkpoint manifest");
  auto field = [&](const std::string& name) {
    if (!std::getline(in, line) || line.compare(0, name.size() + 1, name + " ") != 0)
      throw damaged("no line " + name);
    return line.substr(name.size() + 1);
  };
  auto number = [&](const std::string& name) {
    std::size_t x = 0;
    if (!parse_count(field(name), x)) throw damaged(name + " is not a whole number");
    return x;
  };
  Chunked_run run;
  key = field("key");
  run.command = field("command");
  run.options = field("options");
  run.mesh_path = field("mesh");
  run.mesh_hash = field("mesh_hash");
  run.chunk_size = number("chunk_size");
  run.chosen_vertices = number("chosen_vertices") != 0;
  run.sampled = number("sampled") != 0;
  const std::size_t count = number("base_vertices");
  for (std::size_t i = 0; i < count; ++i) {
    std::size_t v = 0;
    if (!std::getline(in, line)) throw damaged("fewer base vertices than announced");
    if (!parse_count(line, v)) throw damaged("a base vertex is not a whole number");
    run.base_vertices.push_back(v);
  }
  if (run.chunk_size == 0 || run.key() != key) throw damaged("its key does not match its contents");
  return run;
}

void Chunked_run::make_chunks(const Mesh& mesh)
{
  namespace internal = CGAL::Topological_signatures_3::internal;
  // Only the edges matter for the groups: unit weights.
  const internal::Compact_graph graph(mesh, get(boost::vertex_index, mesh), [](Mesh::Edge_index) { return 1.0; });
  const internal::Base_vertex_groups groups =
      internal::group_base_vertices(graph, base_vertices, internal::Multi_source_dijkstra_solver::lanes);
  chunk_order = groups.positions;
  chunk_offsets.assign(1, 0);
  for (std::size_t g = 0; g < groups.size(); ++g)
    if (groups.offsets[g + 1] - chunk_offsets.back() >= chunk_size || g + 1 == groups.size())
      chunk_offsets.push_back(groups.offsets[g + 1]);
}

std::vector<std::size_t> Chunked_run::chunk_vertices(std::size_t k) const
{
  std::vector<std::size_t> vertices;
  for (std::size_t i = 0; i < chunk_length(k); ++i) vertices.push_back(chunk_vertex(k, i));
  return vertices;
}

std::string Chunked_run::key() const
{
  std::ostringstream text;
  // "groups 1": the chunks are cut from the library's groups of base vertices.
  text << command << '\n' << options << '\n' << mesh_hash << '\n' << chunk_size << " groups 1\n"
       << chosen_vertices << sampled << '\n';
  for (std::size_t v : base_vertices) text << v << ' ';
  return fnv1a_hex(text.str());
}

std::string mesh_hash(const Mesh& mesh)
{
  Little_endian_bytes bytes;
  bytes.append_uint64(mesh.number_of_vertices());
  for (Mesh::Vertex_index v : mesh.vertices())
    for (int c = 0; c < 3; ++c) bytes.append_float64(mesh.point(v)[c]);
  for (Mesh::Face_index f : mesh.faces()) {
    bytes.append_uint64(mesh.degree(f));
    for (Mesh::Vertex_index v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) bytes.append_uint64(v);
  }
  const std::vector<unsigned char>& b = bytes.bytes();
  return fnv1a_hex(std::string(b.begin(), b.end()));
}

std::string encode_chunk(const std::string& key, std::size_t k, const std::vector<std::size_t>& vertices,
                         const Chunk_rows& rows)
{
  Little_endian_bytes bytes;
  for (const char* c = chunk_magic; *c; ++c) bytes.append_byte(static_cast<unsigned char>(*c));
  bytes.append_uint64(std::stoull(key, nullptr, 16));
  bytes.append_uint64(k);
  bytes.append_uint64(vertices.size());
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    bytes.append_uint64(vertices[i]);
    bytes.append_uint64(rows[i].size());
    for (double x : rows[i]) bytes.append_float64(x);
  }
  const std::vector<unsigned char>& b = bytes.bytes();
  std::string out(b.begin(), b.end());
  Little_endian_bytes checksum;
  checksum.append_uint64(fnv1a(out));
  out.append(checksum.bytes().begin(), checksum.bytes().end());
  return out;
}

std::size_t encoded_chunk_index(const std::string& bytes)
{
  const std::size_t magic = sizeof chunk_magic - 1;
  std::uint64_t key = 0, index = 0;
  const std::string fields = bytes.substr(0, std::min(bytes.size(), magic + 16)).substr(std::min(bytes.size(), magic));
  Byte_reader reader(fields);
  if (!reader.uint64(key) || !reader.uint64(index)) return static_cast<std::size_t>(-1);
  return static_cast<std::size_t>(index);
}

bool decode_chunk(const std::string& bytes, const Chunked_run& run, const std::string& key_text, std::size_t k,
                  Chunk_rows& rows)
{
  const std::size_t magic = sizeof chunk_magic - 1;
  if (bytes.size() < magic + 8 || bytes.compare(0, magic, chunk_magic) != 0) return false;
  const std::string body = bytes.substr(0, bytes.size() - 8), tail = bytes.substr(bytes.size() - 8);
  std::uint64_t sum = 0, key = 0, index = 0, count = 0;
  if (!Byte_reader(tail).uint64(sum) || sum != fnv1a(body)) return false;
  const std::string fields = body.substr(magic);
  Byte_reader reader(fields);
  if (!reader.uint64(key) || key != std::stoull(key_text, nullptr, 16)) return false;
  if (!reader.uint64(index) || index != k || k >= run.chunk_count()) return false;
  if (!reader.uint64(count) || count != run.chunk_length(k)) return false;
  Chunk_rows got(count);
  for (std::size_t i = 0; i < count; ++i) {
    std::uint64_t vertex = 0, values = 0;
    if (!reader.uint64(vertex) || vertex != run.chunk_vertex(k, i) || !reader.uint64(values)) return false;
    if (values > (fields.size() - reader.position()) / 8) return false;
    got[i].resize(values);
    for (double& x : got[i])
      if (!reader.float64(x)) return false;
  }
  if (reader.position() != fields.size()) return false;
  rows.swap(got);
  return true;
}

Checkpoint_folder::Checkpoint_folder(const std::string& dir, const Chunked_run& run)
    : m_dir(dir), m_run(run), m_key(run.key())
{
  std::error_code error;
  fs::create_directories(dir, error);
  if (error || !fs::is_directory(dir)) throw Usage_error("cannot create the checkpoint folder " + dir);
  if (!fs::exists(manifest_path(dir))) {
    Output_file manifest(manifest_path(dir));
    manifest.stream() << manifest_text(run);
    manifest.commit();
    return;
  }
  const Chunked_run kept = read_checkpoint_run(dir);
  if (kept.key() == m_key) return;
  std::string what = "other base vertices or another chunk size";
  if (kept.command != run.command)
    what = "toposig " + kept.command;
  else if (kept.mesh_hash != run.mesh_hash)
    what = "another mesh (" + kept.mesh_path + ")";
  else if (kept.options != run.options)
    what = "other options (" + kept.options + ")";
  throw Usage_error(dir + " is the checkpoint of a run with " + what +
                    ": give another folder, or empty this one to start again");
}

std::string Checkpoint_folder::chunk_path(std::size_t k) const
{
  return (fs::path(m_dir) / ("chunk-" + std::to_string(k) + ".bin")).string();
}

bool Checkpoint_folder::read_chunk(std::size_t k, Chunk_rows& rows) const
{
  std::ifstream in(chunk_path(k), std::ios::binary);
  if (!in) return false;
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return decode_chunk(bytes.str(), m_run, m_key, k, rows);
}

void Checkpoint_folder::write_chunk(std::size_t k, const Chunk_rows& rows) const
{
  write_encoded_chunk(k, encode_chunk(m_key, k, m_run.chunk_vertices(k), rows));
}

void Checkpoint_folder::write_encoded_chunk(std::size_t k, const std::string& bytes) const
{
  Output_file file(chunk_path(k));
  file.stream().write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  file.commit();
}

std::vector<std::size_t> share_of_chunks(const std::string& share, std::size_t count)
{
  const std::size_t slash = share.find('/');
  std::size_t i = 0, n = 0;
  if (slash == std::string::npos || !parse_count(share.substr(0, slash), i) ||
      !parse_count(share.substr(slash + 1), n) || i < 1 || i > n)
    throw Usage_error("--chunks takes I/N, share I of N with 1 <= I <= N, not \"" + share + "\"");
  std::vector<std::size_t> chunks;
  for (std::size_t k = i - 1; k < count; k += n) {
    chunks.push_back(k);
    if (count - k <= n) break; // k + n would pass count, or overflow
  }
  return chunks;
}

} // namespace toposig
