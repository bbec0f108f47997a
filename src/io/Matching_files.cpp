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

// A matrix of the cache: row-major doubles.
std::vector<double> row_major(const Eigen::MatrixXd& m)
{
  std::vector<double> values(static_cast<std::size_t>(m.size()));
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index j = 0; j < m.cols(); ++j) values[static_cast<std::size_t>(i * m.cols() + j)] = m(i, j);
  return values;
}

bool find_matrix(const Shape_cache& cache, const std::string& key, Eigen::MatrixXd& m)
{
  std::vector<double> values;
  std::size_t rows = 0, columns = 0;
  if (!cache.find_any(key, values, rows, columns)) return false;
  m.resize(static_cast<Eigen::Index>(rows), static_cast<Eigen::Index>(columns));
  for (std::size_t i = 0; i < rows; ++i)
    for (std::size_t j = 0; j < columns; ++j)
      m(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = values[i * columns + j];
  return true;
}

} // namespace

std::string matching_cache_key(int basis_size, int hks_times, int wks_energies, int signature_dimension)
{
  // v3: vertices on no non-degenerate triangle are left out of the basis.
  // v4: with the surface graph.
  return "matching-v4:k" + std::to_string(basis_size) + ":h" + std::to_string(hks_times) + ":w" +
         std::to_string(wks_energies) + ":d" + std::to_string(signature_dimension);
}

bool load_matching_shape(const Shape_cache& cache, const std::string& key, TS::Matching_shape& shape,
                         bool need_signature, std::size_t vertices)
{
  Eigen::MatrixXd values, vectors, mass, areas;
  if (!find_matrix(cache, key + ".eigenvalues", values) || !find_matrix(cache, key + ".eigenvectors", vectors) ||
      !find_matrix(cache, key + ".mass", mass) || !find_matrix(cache, key + ".areas", areas) ||
      !find_matrix(cache, key + ".hks", shape.hks) || !find_matrix(cache, key + ".wks", shape.wks))
    return false;
  shape.signatures.resize(0, 0);
  if (need_signature && !find_matrix(cache, key + ".signatures", shape.signatures)) return false;
  // Entries damaged or of another mesh are a miss (recomputed), never used.
  const Eigen::Index n = static_cast<Eigen::Index>(vertices);
  if (areas.size() != 2 || values.cols() != 1 || mass.cols() != 1 || mass.rows() != n || vectors.rows() != n ||
      values.rows() != vectors.cols() || shape.hks.rows() != n || shape.wks.rows() != n ||
      (need_signature && shape.signatures.rows() != n))
    return false;
  shape.basis.eigenvalues = values.col(0);
  shape.basis.eigenvectors = vectors;
  shape.basis.mass.resize(n, n);
  std::vector<Eigen::Triplet<double>> diagonal;
  for (Eigen::Index i = 0; i < n; ++i) diagonal.emplace_back(i, i, mass(i, 0));
  shape.basis.mass.setFromTriplets(diagonal.begin(), diagonal.end());
  shape.basis.area = areas(0, 0);
  shape.original_area = areas(1, 0);
  // The surface graph: one row (from, to, length) per directed edge.
  Eigen::MatrixXd arcs;
  if (!find_matrix(cache, key + ".graph", arcs) || arcs.cols() != 3) return false;
  std::vector<std::vector<std::pair<std::size_t, double>>> adjacency(vertices);
  for (Eigen::Index r = 0; r < arcs.rows(); ++r) {
    const double from = arcs(r, 0), to = arcs(r, 1);
    if (!(from >= 0 && from < double(vertices) && to >= 0 && to < double(vertices)) || from != std::floor(from) ||
        to != std::floor(to) || !(arcs(r, 2) >= 0))
      return false;
    adjacency[static_cast<std::size_t>(from)].emplace_back(static_cast<std::size_t>(to), arcs(r, 2));
  }
  shape.surface_graph = std::make_shared<const CGAL::Topological_signatures_3::internal::Compact_graph>(adjacency);
  return true;
}

void store_matching_shape(const Shape_cache& cache, const std::string& key, const TS::Matching_shape& shape)
{
  const auto store = [&](const char* what, const Eigen::MatrixXd& m) {
    cache.store(key + what, static_cast<std::size_t>(m.cols()), row_major(m));
  };
  store(".eigenvalues", shape.basis.eigenvalues);
  store(".eigenvectors", shape.basis.eigenvectors);
  store(".mass", Eigen::VectorXd(shape.basis.mass.diagonal()));
  store(".areas", Eigen::Vector2d(shape.basis.area, shape.original_area));
  store(".hks", shape.hks);
  store(".wks", shape.wks);
  if (shape.signatures.size() != 0) store(".signatures", shape.signatures);
  if (shape.surface_graph) {
    const auto& g = *shape.surface_graph;
    Eigen::MatrixXd arcs(static_cast<Eigen::Index>(g.targets.size()), 3);
    for (std::size_t i = 0; i + 1 < g.offsets.size(); ++i)
      for (std::size_t e = g.offsets[i]; e < g.offsets[i + 1]; ++e)
        arcs.row(static_cast<Eigen::Index>(e)) << double(i), double(g.targets[e]), g.weights[e];
    store(".graph", arcs);
  }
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
