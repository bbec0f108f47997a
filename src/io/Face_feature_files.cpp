// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#include "Face_feature_files.h"

#include "Array_io.h"
#include "Progress.h"
#include "Shape_cache.h"
#include "Text_input.h"

#include <CGAL/Topological_signatures_3/Segmentation/face_features.h>
#include <CGAL/Topological_signatures_3/vertex_persistence_diagram.h>

#include <chrono>
#include <cmath>
#include <iostream>
#include <optional>
#include <sstream>
#include <stdexcept>

namespace toposig {

namespace TS = CGAL::Topological_signatures_3;

namespace {

// The library's FaceFeatureCache over the tool's Shape_cache, which reports
// the time of each part computed.
class Feature_file_cache
{
public:
  Feature_file_cache(const std::string& dir, const std::string& mesh_path, bool quiet)
      : m_files(dir, mesh_path), m_mesh(mesh_path), m_quiet(quiet)
  {
  }

  // An entry that `find` returns instead of reading its file (the imported vertex signatures).
  void preload(const std::string& key, std::vector<double> values)
  {
    m_preloaded_key = key;
    m_preloaded = std::move(values);
  }

  bool find(const std::string& key, std::size_t rows, std::size_t columns, std::vector<double>& values)
  {
    if (key == m_preloaded_key && m_preloaded.size() == rows * columns) {
      values = m_preloaded;
      return true;
    }
    if (m_files.find(key, rows, columns, values)) return true;
    if (!m_missed_since) m_missed_since = std::chrono::steady_clock::now();
    return false;
  }

  void store(const std::string& key, std::size_t, std::size_t columns, const std::vector<double>& values)
  {
    if (!m_quiet && m_missed_since)
      std::cerr << m_mesh << ": " << description(key) << " in " << seconds_since(*m_missed_since) << " s\n";
    m_missed_since.reset();
    m_files.store(key, columns, values);
  }

private:
  static std::string description(const std::string& key)
  {
    const auto ends_with = [&](const char* suffix) {
      const std::string s(suffix);
      return key.size() >= s.size() && key.compare(key.size() - s.size(), s.size(), s) == 0;
    };
    if (ends_with(".hks")) return "heat kernel signature";
    if (ends_with(".classical")) return "classical features";
    if (ends_with(".vsig")) return "vertex signatures";
    const std::size_t r = key.find(":r=");
    return "local vertex signatures (r = " + key.substr(r + 3, key.find(':', r + 3) - r - 3) + ")";
  }

  Shape_cache m_files;
  std::string m_mesh;
  bool m_quiet;
  std::string m_preloaded_key;
  std::vector<double> m_preloaded;
  std::optional<std::chrono::steady_clock::time_point> m_missed_since;
};

// The raw signature terms of `toposig signatures MESH --dim 21 --ecc --no-log`,
// read from `file` and checked against `mesh`: every row finite and
// non-negative, each pair term at most half the eccentricity (a distance to
// the diagonal), which a file without --ecc fails; then a few rows are
// recomputed and must agree to 1e-9 of the eccentricity, so that a file of
// other distances (the heat method, exact geodesics), log-scaled or of another
// mesh does not give the training and the test shapes signatures of different
// definitions.
std::vector<double> imported_vertex_signatures(const Mesh& mesh, const std::string& path, const std::string& file)
{
  const std::size_t nv = mesh.number_of_vertices(), terms = 1 + TS::face_signature_terms;
  const std::string command = "toposig signatures MESH --dim 21 --ecc --no-log";
  const std::string advice = ": compute them with " + command;
  std::size_t r = 0, c = 0;
  std::vector<double> values = read_npy_matrix(file, r, c);
  if (r != nv || c != terms)
    throw Usage_error(file + ": shape (" + std::to_string(r) + ", " + std::to_string(c) +
                      ") where the vertex signatures of " + path + " have (" + std::to_string(nv) + ", " +
                      std::to_string(terms) + ")" + advice);
  for (std::size_t v = 0; v < nv; ++v)
    for (std::size_t k = 0; k < terms; ++k) {
      const double x = values[v * terms + k];
      if (!std::isfinite(x) || x < 0)
        throw Usage_error(file + ": vertex " + std::to_string(v) + " has a negative or non-finite value");
      if (k > 0 && x > 0.5 * values[v * terms] * (1 + 1e-9))
        throw Usage_error(file + ": at vertex " + std::to_string(v) +
                          ", a pair term is above half the eccentricity (the first column)" + advice);
    }
  const std::size_t probes = std::min<std::size_t>(nv, 4);
  std::vector<double> computed(terms);
  for (std::size_t p = 0; p < probes; ++p) {
    const std::size_t v = p * nv / probes;
    TS::vertex_signature(mesh, Mesh::Vertex_index(static_cast<Mesh::size_type>(v)), computed.begin(),
                         TS::internal::face_signature_vector_parameters());
    const double* row = &values[v * terms];
    for (std::size_t k = 0; k < terms; ++k)
      if (!(std::abs(row[k] - computed[k]) <= 1e-9 * computed[0])) {
        std::ostringstream message;
        message.precision(17);
        message << file << ": at vertex " << v << ", column " << k << " is " << row[k]
                << " where its Dijkstra signature has " << computed[k]
                << ": of other distances (--distance), log-scaled, or not of " << path << "? Compute them with "
                << command;
        throw Usage_error(message.str());
      }
  }
  return values;
}

} // namespace

std::vector<std::vector<double> > face_features_of(const Mesh& mesh, const std::string& path, const Feature_run& run,
                                                   const std::string& vertex_signature_file)
{
  Feature_file_cache cache(run.cache_dir, path, run.quiet);
  if (!vertex_signature_file.empty()) {
    if (!CGAL::is_triangle_mesh(mesh)) throw std::invalid_argument(path + ": the face features need a triangle mesh");
    const std::string key = std::string(TS::vertex_signatures_version) + ".vsig";
    std::vector<double> values = imported_vertex_signatures(mesh, path, vertex_signature_file);
    Shape_cache(run.cache_dir, path).store(key, 1 + TS::face_signature_terms, values); // kept for later runs
    cache.preload(key, std::move(values));
  }
  std::vector<std::vector<double> > rows(mesh.number_of_faces());
  try {
    TS::compute_face_features<CGAL::Parallel_if_available_tag>(
        mesh, boost::make_iterator_property_map(rows.begin(), get(boost::face_index, mesh)), run.options,
        TS::parameters::number_of_threads(run.threads).feature_cache(std::ref(cache)));
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    const bool hks = what.compare(0, 24, "no heat kernel signature") == 0;
    throw std::invalid_argument(path + ": " + what + (hks ? " (--without-hks leaves it out)" : ""));
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
  return rows;
}

} // namespace toposig
