// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#include "Matching_files.h"
#include "Output_file.h"
#include "Text_input.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <sstream>

namespace toposig {

namespace TS = CGAL::Topological_signatures_3;

namespace {

// --- the per-shape cache: raw doubles behind a header that names what they are.

// Version 2: vertices on no non-degenerate triangle are left out of the basis.
const std::uint64_t cache_magic = 0x32504d4d53544f54ull; // "TOTSMMP2"

void write_matrix(std::ostream& out, const Eigen::MatrixXd& m)
{
  const std::int64_t rows = m.rows(), cols = m.cols();
  out.write(reinterpret_cast<const char*>(&rows), sizeof rows);
  out.write(reinterpret_cast<const char*>(&cols), sizeof cols);
  out.write(reinterpret_cast<const char*>(m.data()), static_cast<std::streamsize>(sizeof(double) * m.size()));
}

bool read_matrix(std::istream& in, Eigen::MatrixXd& m)
{
  std::int64_t rows = 0, cols = 0;
  if (!in.read(reinterpret_cast<char*>(&rows), sizeof rows) || !in.read(reinterpret_cast<char*>(&cols), sizeof cols) ||
      rows < 0 || cols < 0 || rows > (1 << 26) || cols > (1 << 20))
    return false;
  // No more than the rest of the file holds: a damaged size is a miss, not an allocation.
  if (static_cast<unsigned long long>(rows) * static_cast<unsigned long long>(cols) * 8 > bytes_left(in)) return false;
  m.resize(rows, cols);
  return static_cast<bool>(
      in.read(reinterpret_cast<char*>(m.data()), static_cast<std::streamsize>(sizeof(double) * m.size())));
}

} // namespace

std::string file_contents(const std::string& path)
{
  std::ifstream in = open_input_file(path, "input", true);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

std::string matching_cache_path(const std::string& dir, const std::string& mesh_path, int basis_size, int hks_times,
                                int wks_energies, int signature_dimension, std::uint64_t key)
{
  std::string name = mesh_path.substr(mesh_path.find_last_of('/') + 1);
  std::ostringstream s;
  s << dir << '/' << name << ".k" << basis_size << ".h" << hks_times << ".w" << wks_energies << ".d"
    << signature_dimension << '.' << std::hex << key << ".bin";
  return s.str();
}

bool load_matching_shape(const std::string& path, std::uint64_t key, TS::Matching_shape& shape, bool need_signature,
                 std::size_t vertices)
{
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::uint64_t magic = 0, stored = 0;
  if (!in.read(reinterpret_cast<char*>(&magic), sizeof magic) || magic != cache_magic ||
      !in.read(reinterpret_cast<char*>(&stored), sizeof stored) || stored != key)
    return false;
  Eigen::MatrixXd values, vectors, mass, scalars;
  if (!read_matrix(in, values) || !read_matrix(in, vectors) || !read_matrix(in, mass) || !read_matrix(in, scalars) ||
      !read_matrix(in, shape.hks) || !read_matrix(in, shape.wks) || !read_matrix(in, shape.signatures) ||
      scalars.size() != 2 || values.cols() != 1 || mass.cols() != 1 || vectors.rows() != mass.rows())
    return false;
  if (need_signature && shape.signatures.size() == 0) return false;
  // A file damaged or copied from another mesh is a miss (recomputed), never used.
  const Eigen::Index n = static_cast<Eigen::Index>(vertices);
  if (vectors.rows() != n || values.rows() != vectors.cols() || shape.hks.rows() != n || shape.wks.rows() != n ||
      (shape.signatures.size() != 0 && shape.signatures.rows() != n))
    return false;
  for (const Eigen::MatrixXd* m : {&values, &vectors, &mass, &scalars, &shape.hks, &shape.wks, &shape.signatures})
    if (!m->allFinite()) return false;
  shape.basis.eigenvalues = values.col(0);
  shape.basis.eigenvectors = vectors;
  shape.basis.mass.resize(mass.rows(), mass.rows());
  std::vector<Eigen::Triplet<double>> diagonal;
  for (Eigen::Index i = 0; i < mass.rows(); ++i) diagonal.emplace_back(i, i, mass(i, 0));
  shape.basis.mass.setFromTriplets(diagonal.begin(), diagonal.end());
  shape.basis.area = scalars(0, 0);
  shape.original_area = scalars(1, 0);
  return true;
}

void store_matching_shape(const std::string& path, std::uint64_t key, const TS::Matching_shape& shape)
{
  Output_file file(path);
  std::ostream& out = file.stream();
  out.write(reinterpret_cast<const char*>(&cache_magic), sizeof cache_magic);
  out.write(reinterpret_cast<const char*>(&key), sizeof key);
  write_matrix(out, shape.basis.eigenvalues);
  write_matrix(out, shape.basis.eigenvectors);
  write_matrix(out, Eigen::VectorXd(shape.basis.mass.diagonal()));
  write_matrix(out, Eigen::Vector2d(shape.basis.area, shape.original_area));
  write_matrix(out, shape.hks);
  write_matrix(out, shape.wks);
  write_matrix(out, shape.signatures);
  if (!out) throw std::runtime_error("cannot write the cache file " + path);
  file.commit();
}

Mesh read_triangle_mesh(const std::string& path)
{
  Mesh mesh = read_mesh(path);
  require_vertices_and_edges(mesh, path);
  for (auto f : mesh.faces())
    if (mesh.degree(f) != 3)
      throw std::invalid_argument("the mesh " + path + " has a face that is not a triangle: matching needs triangles");
  return mesh;
}

// One 1-based vertex id per line (TOSCA's .vts), as 0-based indices < `limit`.
std::vector<std::size_t> read_vts(const std::string& path, std::size_t limit)
{
  const std::vector<long long> ids =
      read_numbers_per_line(path, "ground-truth", "vertex id", 1, static_cast<long long>(limit));
  if (ids.empty()) throw Usage_error("the ground-truth file " + path + " has no vertex id");
  std::vector<std::size_t> result;
  for (long long id : ids) result.push_back(static_cast<std::size_t>(id - 1));
  return result;
}

const std::string weights_header = "toposig-probe-weights 1 ";

void write_probe_weights(const std::string& path, const std::string& layout, const std::vector<double>& w)
{
  Output_file file(path);
  file.stream() << weights_header << layout << '\n';
  file.stream().precision(17);
  for (double x : w) file.stream() << x << '\n';
  file.commit();
}

std::vector<double> read_probe_weights(const std::string& path, const std::string& expected, std::size_t count)
{
  std::ifstream in = open_input_file(path, "weights");
  std::string line;
  if (std::getline(in, line) && !line.empty() && line.back() == '\r') line.pop_back(); // a file from Windows
  if (!in || line.rfind(weights_header, 0) != 0)
    throw Usage_error(path + " is not a weights file of toposig learn-weights (its first line should start with \"" +
                      weights_header + "\")");
  const std::string layout = line.substr(weights_header.size());
  if (layout != expected)
    throw Usage_error("the weights file " + path + " is for probe functions \"" + layout + "\", this match has \"" +
                      expected + "\" (same --signature-dim, with or without the signature, as learn-weights)");
  std::vector<double> w;
  for (int number = 2; std::getline(in, line); ++number) {
    std::istringstream words(line);
    std::string word, extra;
    if (!(words >> word)) continue;
    char* end = nullptr;
    const double x = std::strtod(word.c_str(), &end);
    if (*end != '\0' || (words >> extra) || !std::isfinite(x) || x <= 0)
      throw Usage_error(path + " line " + std::to_string(number) + ": \"" + line + "\" is not one positive weight");
    w.push_back(x);
  }
  if (in.bad()) throw Usage_error("cannot read the weights file " + path);
  if (w.size() != count)
    throw Usage_error("the weights file " + path + " has " + std::to_string(w.size()) + " weights for " +
                      std::to_string(count) + " probe functions" + (w.size() < count ? " (truncated?)" : ""));
  return w;
}

} // namespace toposig
