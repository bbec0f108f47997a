// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#include "Face_features.h"
#include "Feature_versions.h"
#include "Fnv1a.h"

#include "Array_io.h"
#include "Text_input.h"
#include "Progress.h"
#include "Signature_radii.h"
#include "Output_file.h"

#include <CGAL/Topological_signatures_3.h>
#include <CGAL/Topological_signatures_3/Segmentation/classical_face_features.h>
#include <CGAL/Topological_signatures_3/Segmentation/crf_face_labeling.h>
#include <CGAL/Topological_signatures_3/Segmentation/face_area_quantiles.h>
#include <CGAL/Topological_signatures_3/Segmentation/face_signatures.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace toposig {

namespace TS = CGAL::Topological_signatures_3;
namespace fs = std::filesystem;

namespace {

// The versions (Feature_versions.h) key the cache: old files are then ignored.
const std::string local_signature_version = std::string("local-") + signature_version;

// The cache file of one mesh and one kind of feature: named after the mesh
// file, keyed by its absolute path, size and modification time, and the
// definition of the features, so that a changed mesh is never read stale.
std::string cache_file(const std::string& dir, const std::string& mesh_path, const std::string& what)
{
  std::error_code error;
  const fs::path absolute = fs::absolute(mesh_path, error);
  std::ostringstream key;
  key << absolute.string() << '\n' << fs::file_size(mesh_path, error) << '\n';
  const auto time = fs::last_write_time(mesh_path, error);
  key << (error ? 0 : time.time_since_epoch().count()) << '\n' << what;
  std::ostringstream name;
  name << fs::path(mesh_path).stem().string() << '-' << std::hex << std::setw(16) << std::setfill('0')
       << fnv1a(key.str()) << ".npy";
  return (fs::path(dir) / name.str()).string();
}

void write_matrix(const std::string& path, const std::vector<double>& values, std::size_t columns)
{
  Output_file out(path);
  write_npy(out.stream(), values, columns);
  out.commit();
}

// A cached matrix of the expected shape, or false (absent, or another shape:
// then it is recomputed and overwritten).
bool read_cached(const std::string& path, std::size_t rows, std::size_t columns, std::vector<double>& values)
{
  if (!fs::exists(path)) return false;
  try {
    std::size_t r = 0, c = 0;
    values = read_npy_matrix(path, r, c);
    if (r != rows || c != columns) return false;
    // A damaged cache file is a miss (recomputed and rewritten), not an error.
    for (double x : values)
      if (!std::isfinite(x)) return false;
    return true;
  } catch (const Usage_error&) {
    return false;
  }
}

// The vectors of the cached vertex signatures, global and local: raw
// distances, the eccentricity first, then the pair terms.
auto cached_signature_parameters()
{
  return TS::parameters::signature_dimension(1 + cached_signature_terms)
      .use_log_scaling(false)
      .add_eccentricity_term(true);
}

// The points (birth, death) of each vertex's diagram, kept while the global
// signatures are computed so that the local ones, whose radii wait for the
// mean eccentricity, need no second pass over the distances.  16 bytes a
// point: as `toposig diagrams`, which keeps every diagram too.
typedef std::vector<std::vector<std::pair<double, double> > > Kept_diagrams;

// The vertex signatures of the geodesic balls of each finite radius of
// `options` (r times `scale`, the mean eccentricity), laid out as the global
// ones (the clipped eccentricity, then the pair terms; empty for the global
// radius), from the cache when there: the radii missing from it are computed
// from `kept` when given, else in one pass over the diagrams.
std::vector<std::vector<double> > local_vertex_signatures(const Mesh& mesh, const std::string& path,
                                                         const Feature_options& options, double scale,
                                                         const Kept_diagrams* kept)
{
  const std::size_t nv = mesh.number_of_vertices(), terms = 1 + cached_signature_terms;
  const std::vector<double>& radii = options.signature_radii;
  std::vector<std::vector<double> > result(radii.size());
  std::vector<std::string> files(radii.size());
  std::vector<std::size_t> missing;
  for (std::size_t k = 0; k < radii.size(); ++k) {
    if (std::isinf(radii[k])) continue;
    std::ostringstream key;
    key.precision(17);
    key << local_signature_version << ":r=" << signature_radius_text(radii[k]) << ":R=" << radii[k] * scale;
    if (!options.cache_dir.empty()) files[k] = cache_file(options.cache_dir, path, key.str() + ".lsig");
    if (files[k].empty() || !read_cached(files[k], nv, terms, result[k])) missing.push_back(k);
  }
  if (missing.empty()) return result;
  const auto start = std::chrono::steady_clock::now();
  for (std::size_t k : missing) result[k].assign(nv * terms, 0.);
  const auto fill = [&](std::size_t i, const auto& diagram) {
    for (std::size_t k : missing)
      TS::signature_vector(diagram, result[k].begin() + i * terms,
                           cached_signature_parameters().ball_radius(radii[k] * scale));
  };
  if (kept) {
    for (std::size_t i = 0; i < nv; ++i) fill(i, (*kept)[i]);
  } else {
    const auto vertex_index = get(boost::vertex_index, mesh);
    TS::visit_vertex_persistence_diagrams<CGAL::Parallel_if_available_tag>(
        mesh, [&](auto v, const TS::Persistence_diagram& diagram) { fill(get(vertex_index, v), diagram); },
        TS::parameters::number_of_threads(options.threads));
  }
  if (!options.quiet)
    std::cerr << path << ": local vertex signatures (" << missing.size() << " radii) in " << seconds_since(start) << " s\n";
  for (std::size_t k : missing)
    if (!files[k].empty()) write_matrix(files[k], result[k], terms);
  return result;
}

} // namespace

std::vector<std::string> face_feature_names(const Feature_options& options)
{
  std::vector<std::string> names;
  if (options.with_classical) names = TS::classical_face_feature_names(TS::Classical_face_feature_options());
  if (options.with_hks)
    for (int i = 0; i < hks_times; ++i) names.push_back("hks_" + std::to_string(i));
  if (options.with_signature) {
    const std::string suffix = options.signature_quantiles ? "_q" : "";
    for (double radius : options.signature_radii) {
      const std::string prefix = std::isinf(radius) ? "sig_" : "sig@" + signature_radius_text(radius) + "_";
      if (std::isinf(radius)) names.push_back(prefix + "ecc" + suffix);
      for (std::size_t i = 0; i < options.signature_dim; ++i) names.push_back(prefix + std::to_string(i) + suffix);
    }
  }
  return names;
}

Face_features compute_face_features(const Mesh& mesh, const std::string& path, const Feature_options& options,
                                    const std::string& vertex_signature_file)
{
  if (!CGAL::is_triangle_mesh(mesh)) throw std::invalid_argument(path + ": the face features need a triangle mesh");
  if (options.signature_dim > cached_signature_terms)
    throw Usage_error("--signature-dim must be at most " + std::to_string(cached_signature_terms));
  if (!options.cache_dir.empty()) {
    std::error_code error;
    fs::create_directories(options.cache_dir, error);
    if (error) throw Usage_error("cannot create the cache folder " + options.cache_dir + ": " + error.message());
  }
  const std::size_t nf = mesh.number_of_faces(), nv = mesh.number_of_vertices();
  Face_features result;
  const TS::Face_adjacency adjacency = TS::face_adjacency(mesh);
  result.face_areas = adjacency.face_areas;
  result.adjacency = adjacency.edges;
  result.adjacency_weights = adjacency.weights;
  double area = 0;
  for (double a : result.face_areas) area += a;
  if (!(area > 0) || !std::isfinite(area)) throw Usage_error(path + ": the mesh has no area");

  // The heat kernel signature of the mesh scaled to unit area (scale-invariant,
  // its times set by the spectrum: those of the matching module), at every
  // vertex; a face takes the mean of its three vertices'.
  std::vector<double> face_hks;
  const std::size_t hks_columns = options.with_hks ? static_cast<std::size_t>(hks_times) : 0;
  if (options.with_hks) {
    const std::string file =
        options.cache_dir.empty() ? "" : cache_file(options.cache_dir, path, std::string(hks_version) + ".hks");
    if (file.empty() || !read_cached(file, nf, hks_columns, face_hks)) {
      const auto start = std::chrono::steady_clock::now();
      face_hks = face_heat_kernel_signatures(mesh, path, area);
      if (!options.quiet) std::cerr << path << ": heat kernel signature in " << seconds_since(start) << " s\n";
      if (!file.empty()) write_matrix(file, face_hks, hks_columns);
    }
  }

  std::vector<double> classical;
  std::size_t classical_columns = 0;
  if (options.with_classical) {
    const TS::Classical_face_feature_options classical_options;
    classical_columns = TS::classical_face_feature_names(classical_options).size();
    const std::string file =
        options.cache_dir.empty() ? "" : cache_file(options.cache_dir, path, std::string(classical_version) + ".classical");
    if (file.empty() || !read_cached(file, nf, classical_columns, classical)) {
      const auto start = std::chrono::steady_clock::now();
      try {
        classical = TS::classical_face_features(mesh, classical_options);
      } catch (const std::invalid_argument& e) {
        throw std::invalid_argument(path + ": " + e.what());
      }
      if (!options.quiet) std::cerr << path << ": classical features in " << seconds_since(start) << " s\n";
      if (!file.empty()) write_matrix(file, classical, classical_columns);
    }
  }

  // One row per face: the columns of each signature radius in turn.
  std::vector<std::vector<double> > face_signature(nf);
  std::size_t signature_columns = 0;
  if (options.with_signature) {
    // The global signatures come first even when only local ones are kept:
    // their eccentricities give the mesh's scale, and so the balls' radii.
    const std::size_t terms = 1 + cached_signature_terms;
    std::vector<double> vertex_signatures;
    Kept_diagrams kept_diagrams;
    const std::string file =
        options.cache_dir.empty() ? "" : cache_file(options.cache_dir, path, std::string(signature_version) + ".vsig");
    if (!vertex_signature_file.empty()) {
      const std::string command = "toposig signatures MESH --dim 21 --ecc --no-log";
      const std::string advice = ": compute them with " + command;
      std::size_t r = 0, c = 0;
      vertex_signatures = read_npy_matrix(vertex_signature_file, r, c);
      if (r != nv || c != terms)
        throw Usage_error(vertex_signature_file + ": shape (" + std::to_string(r) + ", " + std::to_string(c) +
                          ") where the vertex signatures of " + path + " have (" + std::to_string(nv) + ", " +
                          std::to_string(terms) + ")" + advice);
      // Raw distances with the eccentricity first, as `toposig signatures --dim 21
      // --ecc --no-log` writes them: every row finite and non-negative, each pair
      // term at most half the eccentricity (a distance to the diagonal), which a
      // file without --ecc fails.  Then a few rows are recomputed here and must
      // agree to 1e-9 of the eccentricity: a file of other distances (the heat
      // method, exact geodesics), log-scaled or of another mesh would give the
      // training and the test shapes signatures of different definitions.
      for (std::size_t v = 0; v < nv; ++v)
        for (std::size_t c = 0; c < terms; ++c) {
          const double x = vertex_signatures[v * terms + c];
          if (!std::isfinite(x) || x < 0)
            throw Usage_error(vertex_signature_file + ": vertex " + std::to_string(v) + " has a negative or non-finite value");
          if (c > 0 && x > 0.5 * vertex_signatures[v * terms] * (1 + 1e-9))
            throw Usage_error(vertex_signature_file + ": at vertex " + std::to_string(v) +
                              ", a pair term is above half the eccentricity (the first column)" + advice);
        }
      const std::size_t probes = std::min<std::size_t>(nv, 4);
      std::vector<double> computed(terms);
      for (std::size_t k = 0; k < probes; ++k) {
        const std::size_t v = k * nv / probes;
        TS::vertex_signature(mesh, Mesh::Vertex_index(static_cast<Mesh::size_type>(v)), computed.begin(),
                             cached_signature_parameters());
        const double* row = &vertex_signatures[v * terms];
        for (std::size_t c = 0; c < terms; ++c)
          if (!(std::abs(row[c] - computed[c]) <= 1e-9 * computed[0])) {
            std::ostringstream message;
            message.precision(17);
            message << vertex_signature_file << ": at vertex " << v << ", column " << c << " is " << row[c]
                    << " where its Dijkstra signature has " << computed[c]
                    << ": of other distances (--distance), log-scaled, or not of " << path
                    << "? Compute them with " << command;
            throw Usage_error(message.str());
          }
      }
      if (!file.empty()) write_matrix(file, vertex_signatures, terms);
    } else if (file.empty() || !read_cached(file, nv, terms, vertex_signatures)) {
      const auto start = std::chrono::steady_clock::now();
      // The diagrams are kept when the list has a local radius (whose cached
      // columns, keyed by R, cannot be looked up before the mean eccentricity).
      bool keep = false;
      for (double radius : options.signature_radii) keep = keep || !std::isinf(radius);
      if (keep) kept_diagrams.resize(nv);
      vertex_signatures.assign(nv * terms, 0.);
      const auto vertex_index = get(boost::vertex_index, mesh);
      TS::visit_vertex_persistence_diagrams<CGAL::Parallel_if_available_tag>(
          mesh,
          [&](auto v, const TS::Persistence_diagram& diagram) {
            const std::size_t i = get(vertex_index, v);
            TS::signature_vector(diagram, vertex_signatures.begin() + i * terms, cached_signature_parameters());
            if (keep)
              for (const TS::Persistence_point& p : diagram) kept_diagrams[i].emplace_back(p.birth, p.death);
          },
          TS::parameters::number_of_threads(options.threads));
      if (!options.quiet) std::cerr << path << ": vertex signatures in " << seconds_since(start) << " s\n";
      if (!file.empty()) write_matrix(file, vertex_signatures, terms);
    }
    // Raw distances divided by the mean eccentricity of the vertices: the
    // signature of a scaled copy of the mesh is the same (without the log
    // scaling the vector is homogeneous of degree 1 in the distances), and
    // an intrinsic scale suits geodesic quantities better than sqrt(area)
    // (measured on the benchmark: kNN accuracy up by 10-14 points on Hand,
    // Bird, Airplane, down by 3-6 on Table, FourLeg).
    double scale = 0;
    for (std::size_t v = 0; v < nv; ++v) scale += vertex_signatures[v * terms] / double(nv);
    if (!(scale > 0)) throw Usage_error(path + ": every vertex has eccentricity 0");
    const std::vector<std::vector<double> > local =
        local_vertex_signatures(mesh, path, options, scale, kept_diagrams.empty() ? nullptr : &kept_diagrams);
    const auto vertex_index = get(boost::vertex_index, mesh);
    const auto face_map_of = [&](std::vector<std::vector<double> >& per_face) {
      return boost::make_iterator_property_map(per_face.begin(), get(boost::face_index, mesh));
    };
    for (std::size_t k = 0; k < options.signature_radii.size(); ++k) {
      const bool global = std::isinf(options.signature_radii[k]);
      const std::vector<double>& values = global ? vertex_signatures : local[k];
      const std::size_t first = global ? 0 : 1, kept_terms = 1 + options.signature_dim - first;
      std::vector<std::vector<double> > kept(nv), per_face(nf);
      for (std::size_t v = 0; v < nv; ++v)
        for (std::size_t c = first; c < first + kept_terms; ++c) kept[v].push_back(values[v * terms + c] / scale);
      TS::face_signatures(mesh, boost::make_iterator_property_map(kept.begin(), vertex_index), face_map_of(per_face));
      // Quantiles: the raw values of one part differ more between the shapes of
      // a category than between the parts of one shape (measured on the
      // benchmark: kNN accuracy 61.8 -> 66.6 % on average, Human +14, Mech +10).
      if (options.signature_quantiles) TS::face_area_quantiles(mesh, face_map_of(per_face));
      for (std::size_t f = 0; f < nf; ++f)
        face_signature[f].insert(face_signature[f].end(), per_face[f].begin(), per_face[f].end());
      signature_columns += kept_terms;
    }
  }

  result.columns = classical_columns + hks_columns + signature_columns;
  result.values.resize(nf * result.columns);
  for (std::size_t f = 0; f < nf; ++f) {
    double* row = &result.values[f * result.columns];
    for (std::size_t c = 0; c < classical_columns; ++c) row[c] = classical[f * classical_columns + c];
    for (std::size_t c = 0; c < hks_columns; ++c) row[classical_columns + c] = face_hks[f * hks_columns + c];
    for (std::size_t c = 0; c < signature_columns; ++c)
      row[classical_columns + hks_columns + c] = face_signature[f][c];
  }
  // The classifiers read single precision: a value beyond its range would be
  // infinite there (XGBoost refuses it without naming it).
  for (std::size_t i = 0; i < result.values.size(); ++i)
    if (!std::isfinite(static_cast<float>(result.values[i])))
      throw Usage_error(path + ": the feature " + face_feature_names(options)[i % result.columns] + " of face " +
                        std::to_string(i / result.columns) + " is " +
                        (std::isfinite(result.values[i]) ? "beyond single precision" : "not finite") + " (degenerate mesh?)");
  return result;
}

} // namespace toposig
