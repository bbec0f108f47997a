// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

// `toposig match` (functional maps with the signature as probe functions) and
// `toposig evaluate-map` (geodesic errors against a ground truth).

#include "Command_line.h"
#include "Progress.h"
#include "Commands.h"
#include "Mesh_io.h"
#include "Output_file.h"

#include <CGAL/Topological_signatures_3/Shape_matching/map_evaluation.h>
#include <CGAL/Topological_signatures_3/Shape_matching/match_shapes.h>
#include <CGAL/Topological_signatures_3/Shape_matching/probe_weight_learning.h>
#include <CGAL/Topological_signatures_3/distance_backends.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <iterator>
#include <map>
#include <memory>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace toposig {

namespace TS = CGAL::Topological_signatures_3;

namespace {

const char* match_help =
    "usage: toposig match SOURCE TARGET --output MAP [--without-signature] [--initial-output MAP0]\n"
    "                     [--basis-size K] [--fmap-size K] [--alpha A] [--beta B] [--signature-weight W]\n"
    "                     [--signature-dim D] [--icp N] [--no-zoomout] [--zoomout-start K]\n"
    "                     [--zoomout-step S] [--refine-map F] [--probe-weights W] [--cache DIR] [--quiet]\n"
    "\n"
    "Computes a point-to-point map from SOURCE to TARGET (triangle meshes) with a\n"
    "functional map: both meshes are scaled to unit area; the probe functions are\n"
    "the heat and wave kernel signatures (every 4th of 100 times / energies) and the\n"
    "D components of the topological signature, each of unit L2 norm; the map of\n"
    "size --fmap-size preserves them and commutes with the Laplace-Beltrami\n"
    "operators; its point-to-point map is refined by spectral ICP (--icp N\n"
    "iterations, default 0) and ZoomOut (from --zoomout-start up to --basis-size by\n"
    "--zoomout-step).  MAP: one line per source vertex, the 0-based index of its\n"
    "image on TARGET.  Timings go to standard output.\n"
    "\n"
    "  --output MAP          the refined map (also -o)\n"
    "  --initial-output F    also the map before refinement (ICP and ZoomOut)\n"
    "  --without-signature   HKS and WKS only\n"
    "  --basis-size K        Laplace-Beltrami eigenpairs per shape (default 120)\n"
    "  --fmap-size K         size of the estimated functional map (default 30, or\n"
    "                        --basis-size if smaller)\n"
    "  --alpha A             weight of the commutativity with the Laplacians, on\n"
    "                        eigenvalues divided by lambda_K of SOURCE (default 1)\n"
    "  --beta B              weight of the descriptor-commutativity term (every\n"
    "                        2nd probe's multiplication operator; default 0.1)\n"
    "  --signature-weight W  weight of each signature probe (default 1)\n"
    "  --probe-weights W     one weight per probe function, from learn-weights\n"
    "                        (learned with the same --signature-dim, and with or\n"
    "                        without the signature as here; the other options may\n"
    "                        differ from learn-weights'); default: all 1\n"
    "  --signature-dim D     components of the signature (default 10)\n"
    "  --icp N               spectral ICP iterations before ZoomOut (default 0)\n"
    "  --no-zoomout          no ZoomOut\n"
    "  --zoomout-start K     ZoomOut starts from the K x K block, at most --fmap-size\n"
    "                        (default 20, or --fmap-size if smaller)\n"
    "  --zoomout-step S      ZoomOut step (default 5)\n"
    "  --refine-map F        no estimation: refine the map in file F (as written by\n"
    "                        match) from its functional map of size --fmap-size\n"
    "  --cache DIR           keep each shape's basis and descriptors in DIR and\n"
    "                        reuse them when the mesh file and parameters are the same\n"
    "  --quiet               no timings\n";

const char* evaluate_help =
    "usage: toposig evaluate-map SOURCE TARGET MAP [MAP...] --truth SRC.vts TGT.vts [--sym TGT.sym.vts]\n"
    "                            [--distance unfolded|dijkstra|exact|heat] [--curve FILE.csv]\n"
    "\n"
    "Geodesic errors of maps from SOURCE to TARGET (files as `match` writes them)\n"
    "at the ground-truth points: point k of the truth files (1-based vertex ids,\n"
    "one per line, as in TOSCA's .vts) is source vertex SRC[k], whose true image is\n"
    "TGT[k].  The error is the distance on TARGET (--distance) from the\n"
    "image to TGT[k], divided by sqrt(area(TARGET)); with --sym, the\n"
    "symmetry-aware error is the smaller of that and the distance to TGT.sym[k],\n"
    "the same point under the left-right symmetry.  Prints, for each map, the mean\n"
    "error and the fractions of points within 0.05 and 0.1 (strict, then\n"
    "symmetry-aware).\n"
    "\n"
    "  --truth SRC TGT   the ground-truth files (two values)\n"
    "  --sym F           the symmetric ground truth on TARGET\n"
    "  --distance B      unfolded (default: Dijkstra on the edges and on the\n"
    "                    diagonals of adjacent triangles unfolded flat: about\n"
    "                    5 % above exact), dijkstra (the edges only: about 12 %\n"
    "                    above exact), exact (polyhedral geodesics, about 1 s per\n"
    "                    true image on 5,000 vertices) or heat (heat method)\n"
    "  --curve FILE.csv  the cumulative curves, r from 0 to 0.25 by 0.0025: columns\n"
    "                    r, then strict and symmetry-aware fractions of each map\n";

const char* learn_help =
    "usage: toposig learn-weights --output W [--without-signature] [--regularization R]\n"
    "                             [--basis-size K] [--fmap-size K] [--alpha A] [--signature-dim D]\n"
    "                             [--cache DIR] [--quiet] SRC TGT SRC.vts TGT.vts [SRC TGT SRC.vts TGT.vts ...]\n"
    "\n"
    "Learns one weight per probe function of `toposig match` (the HKS, WKS and\n"
    "signature columns) from training pairs of meshes whose correspondence is known\n"
    "at some points (SRC.vts, TGT.vts: 1-based vertex ids, point k of one file\n"
    "corresponding to point k of the other, as in TOSCA): the weights for which the\n"
    "functional maps estimated from the weighted probes (descriptor preservation and\n"
    "Laplacian commutativity) come closest, in the Frobenius norm, to the true\n"
    "functional maps of the pairs (Corman, Ovsjanikov, Chambolle 2014, with one\n"
    "weight per probe), with a penalty R sum_j (ln w_j^2)^2 that keeps them near 1;\n"
    "then rescaled so that their squares have mean 1.\n"
    "W is for `toposig match --probe-weights W`.\n"
    "\n"
    "  --output W          the weights file (also -o)\n"
    "  --without-signature HKS and WKS only (then use match --without-signature)\n"
    "  --regularization R  the penalty on the log-weights (default 0.02)\n"
    "  --basis-size, --fmap-size, --alpha, --signature-dim, --cache: as for match\n"
    "  --quiet             no report\n";

std::string file_contents(const std::string& path)
{
  std::ifstream in = open_input_file(path, "input", true);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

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

std::string cache_path(const std::string& dir, const std::string& mesh_path, const TS::Matching_parameters& p,
                       std::uint64_t key)
{
  std::string name = mesh_path.substr(mesh_path.find_last_of('/') + 1);
  std::ostringstream s;
  s << dir << '/' << name << ".k" << p.basis_size << ".h" << p.hks_times << ".w" << p.wks_energies << ".d"
    << p.signature_dimension << '.' << std::hex << key << ".bin";
  return s.str();
}

bool load_cached(const std::string& path, std::uint64_t key, TS::Matching_shape& shape, bool need_signature,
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

void store_cached(const std::string& path, std::uint64_t key, const TS::Matching_shape& shape)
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
    if (mesh.degree(f) != 3) throw Usage_error("the mesh " + path + " has a face that is not a triangle: match needs triangles");
  return mesh;
}

// A triangle mesh with more vertices than the basis asks.
Mesh read_matching_mesh(const std::string& path, const TS::Matching_parameters& p)
{
  Mesh mesh = read_triangle_mesh(path);
  if (mesh.number_of_vertices() <= static_cast<std::size_t>(p.basis_size))
    throw Usage_error("--basis-size " + std::to_string(p.basis_size) + " needs meshes of more vertices (" +
                      std::to_string(mesh.number_of_vertices()) + ")");
  return mesh;
}

TS::Matching_shape shape_of(const std::string& path, const Mesh& mesh, const TS::Matching_parameters& p,
                            const std::string& cache_dir, bool quiet, const char* role)
{
  const auto start = std::chrono::steady_clock::now();
  TS::Matching_shape shape;
  std::string cached;
  std::uint64_t key = 0;
  if (!cache_dir.empty()) {
    std::error_code error;
    std::filesystem::create_directories(cache_dir, error);
    if (error) throw Usage_error("cannot create the cache folder " + cache_dir + ": " + error.message());
    key = std::hash<std::string>()(file_contents(path));
    cached = cache_path(cache_dir, path, p, key);
    if (load_cached(cached, key, shape, p.use_signature, mesh.number_of_vertices())) {
      if (!quiet) std::cout << role << ": " << mesh.number_of_vertices() << " vertices, from the cache in "
                            << seconds_since(start) << " s\n";
      return shape;
    }
  }
  shape = TS::prepare_matching_shape(mesh, p, p.use_signature);
  if (!cached.empty()) store_cached(cached, key, shape);
  if (!quiet) std::cout << role << ": " << mesh.number_of_vertices() << " vertices, basis and descriptors"
                        << (p.use_signature ? " and signatures" : "") << " in " << seconds_since(start) << " s\n";
  return shape;
}

void write_map(Output_file& file, const TS::Point_to_point_map& map)
{
  for (std::size_t t : map) file.stream() << t << '\n';
  file.commit();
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

// One 0-based target index per line, one line per source vertex.
TS::Point_to_point_map read_map(const std::string& path, std::size_t source_vertices, std::size_t target_vertices)
{
  if (target_vertices == 0) throw Usage_error("the target mesh has no vertex");
  const std::vector<long long> map =
      read_numbers_per_line(path, "map", "target vertex index", 0, static_cast<long long>(target_vertices) - 1);
  if (map.size() != source_vertices)
    throw Usage_error(path + " has " + std::to_string(map.size()) + " lines for the " +
                      std::to_string(source_vertices) + " source vertices");
  return TS::Point_to_point_map(map.begin(), map.end());
}

double mean(const std::vector<double>& v)
{
  double s = 0;
  for (double x : v) s += x;
  return v.empty() ? 0 : s / double(v.size());
}

// The options that match and learn-weights share.
TS::Matching_parameters matching_parameters(const Command_line& cl)
{
  TS::Matching_parameters p;
  p.use_signature = !cl.has("--without-signature");
  if (!p.use_signature)
    for (const char* option : {"--signature-weight", "--signature-dim"})
      if (cl.has(option)) throw Usage_error(std::string(option) + " is for the signature: not with --without-signature");
  p.basis_size = static_cast<int>(cl.integer("--basis-size", p.basis_size, 3, 1000));
  // Without --fmap-size, the default is cut to a smaller basis.
  p.fmap_size = static_cast<int>(cl.integer("--fmap-size", std::min(p.fmap_size, p.basis_size), 2, p.basis_size));
  p.commutativity_weight = cl.non_negative_number("--alpha", p.commutativity_weight);
  p.signature_weight = cl.non_negative_number("--signature-weight", p.signature_weight);
  p.descriptor_commutativity_weight = cl.non_negative_number("--beta", p.descriptor_commutativity_weight);
  p.signature_dimension = static_cast<int>(cl.integer("--signature-dim", p.signature_dimension, 1, 1000));
  if (p.use_signature && p.signature_weight == 0) p.use_signature = false;
  return p;
}

// The probe functions of `p`, as a weights file names them.
std::string probe_layout(const TS::Matching_parameters& p)
{
  const std::array<int, 3> n = TS::internal::probe_function_counts(p);
  return "hks " + std::to_string(n[0]) + " wks " + std::to_string(n[1]) + " signature " + std::to_string(n[2]);
}

const std::string weights_header = "toposig-probe-weights 1 ";

void write_probe_weights(const std::string& path, const TS::Matching_parameters& p, const std::vector<double>& w)
{
  Output_file file(path);
  file.stream() << weights_header << probe_layout(p) << '\n';
  file.stream().precision(17);
  for (double x : w) file.stream() << x << '\n';
  file.commit();
}

std::vector<double> read_probe_weights(const std::string& path, const TS::Matching_parameters& p)
{
  std::ifstream in = open_input_file(path, "weights");
  std::string line;
  if (std::getline(in, line) && !line.empty() && line.back() == '\r') line.pop_back(); // a file from Windows
  if (!in || line.rfind(weights_header, 0) != 0)
    throw Usage_error(path + " is not a weights file of toposig learn-weights (its first line should start with \"" +
                      weights_header + "\")");
  const std::string layout = line.substr(weights_header.size()), expected = probe_layout(p);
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
  const std::array<int, 3> n = TS::internal::probe_function_counts(p);
  const std::size_t count = static_cast<std::size_t>(n[0] + n[1] + n[2]);
  if (w.size() != count)
    throw Usage_error("the weights file " + path + " has " + std::to_string(w.size()) + " weights for " +
                      std::to_string(count) + " probe functions" + (w.size() < count ? " (truncated?)" : ""));
  return w;
}

} // namespace

int run_match(const std::vector<std::string>& args)
{
  Command_line cl(args,
                  {"--output", "-o", "--initial-output", "--basis-size", "--fmap-size", "--alpha", "--signature-weight",
                   "--signature-dim", "--icp", "--zoomout-start", "--zoomout-step", "--cache", "--refine-map", "--beta",
                   "--probe-weights"},
                  {"--help", "-h", "--without-signature", "--no-zoomout", "--quiet"});
  if (print_help_if_asked(cl, match_help)) return 0;
  const auto start = std::chrono::steady_clock::now();
  if (cl.positional().size() != 2) throw Usage_error("a SOURCE and a TARGET mesh are needed (see --help)");
  const std::string output = output_option(cl);
  if (output.empty()) throw Usage_error("--output MAP is needed");
  TS::Matching_parameters p = matching_parameters(cl);
  p.icp_iterations = static_cast<int>(cl.integer("--icp", 0, 0, 1000));
  p.zoomout = !cl.has("--no-zoomout");
  if (!p.zoomout && (cl.has("--zoomout-start") || cl.has("--zoomout-step")))
    throw Usage_error("--zoomout-start and --zoomout-step are for ZoomOut: not with --no-zoomout");
  if (cl.has("--refine-map"))
    for (const char* option : {"--probe-weights", "--alpha", "--beta", "--signature-weight", "--signature-dim"})
      if (cl.has(option))
        throw Usage_error(std::string(option) + " is for the estimation of the map, which --refine-map skips");
  p.zoomout_start = static_cast<int>(cl.integer("--zoomout-start", p.zoomout_start, 2, p.basis_size));
  if (cl.has("--zoomout-start") && p.zoomout_start > p.fmap_size)
    throw Usage_error("--zoomout-start " + std::to_string(p.zoomout_start) + " is above --fmap-size " +
                      std::to_string(p.fmap_size) + ": ZoomOut starts from a block of the estimated map");
  p.zoomout_step = static_cast<int>(cl.integer("--zoomout-step", p.zoomout_step, 1, p.basis_size));
  if (cl.has("--probe-weights")) {
    if (cl.has("--signature-weight"))
      throw Usage_error("--signature-weight and --probe-weights both given: the weights file has the signature's weights");
    p.probe_weights = read_probe_weights(cl.value("--probe-weights", ""), p);
  }
  const bool quiet = cl.has("--quiet");
  const std::string cache_dir = cl.value("--cache", "");

  const std::string source_path = cl.positional()[0], target_path = cl.positional()[1];
  const Mesh source_mesh = read_matching_mesh(source_path, p), target_mesh = read_matching_mesh(target_path, p);
  // Opened before the computation: an unwritable path fails at once.
  Output_file map_file(output);
  std::unique_ptr<Output_file> initial_file;
  if (cl.has("--initial-output")) initial_file = std::make_unique<Output_file>(cl.value("--initial-output", ""));
  // A map to refine is read before the shapes are prepared, so that a bad file
  // fails at once; refining uses the bases only, not the signatures.
  const bool refine = cl.has("--refine-map");
  const TS::Point_to_point_map given =
      refine ? read_map(cl.value("--refine-map", ""), source_mesh.number_of_vertices(), target_mesh.number_of_vertices())
             : TS::Point_to_point_map();
  TS::Matching_parameters shape_parameters = p;
  if (refine) shape_parameters.use_signature = false;
  const TS::Matching_shape source = shape_of(source_path, source_mesh, shape_parameters, cache_dir, quiet, "source");
  const TS::Matching_shape target = shape_of(target_path, target_mesh, shape_parameters, cache_dir, quiet, "target");
  const auto matching = std::chrono::steady_clock::now();
  const TS::Matching_result result =
      refine ? TS::refine_point_to_point_map(source, target, given, p) : TS::match_shapes(source, target, p);
  if (!quiet) std::cout << "functional map and refinement in " << seconds_since(matching) << " s\n";
  if (initial_file) write_map(*initial_file, result.initial);
  write_map(map_file, result.final_map());
  if (!quiet) std::cout << "total " << seconds_since(start) << " s\n";
  return 0;
}

int run_evaluate_map(const std::vector<std::string>& args)
{
  // --truth takes two values: the parser knows one, so the second is the first positional after it.
  std::vector<std::string> rest;
  std::vector<std::string> truth;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const bool with_value = args[i].rfind("--truth=", 0) == 0; // --truth=SRC TGT
    if (args[i] == "--truth" || with_value) {
      const std::size_t files = with_value ? 1 : 2;
      if (i + files >= args.size() || args[i + files].rfind("--", 0) == 0 ||
          (files == 2 && args[i + 1].rfind("--", 0) == 0) || (with_value && args[i].size() == 8))
        throw Usage_error("--truth needs two files, SRC.vts TGT.vts");
      if (!truth.empty()) throw Usage_error("--truth given twice: give one pair SRC.vts TGT.vts");
      truth = {with_value ? args[i].substr(8) : args[i + 1], args[i + files]};
      i += files;
    } else {
      rest.push_back(args[i]);
    }
  }
  Command_line cl(rest, {"--sym", "--curve", "--distance"}, {"--help", "-h"});
  if (print_help_if_asked(cl, evaluate_help)) return 0;
  if (cl.positional().size() < 3) throw Usage_error("SOURCE, TARGET and at least one MAP are needed (see --help)");
  if (truth.empty()) throw Usage_error("--truth SRC.vts TGT.vts is needed");
  const Mesh source = read_mesh(cl.positional()[0]);
  const Mesh target = read_triangle_mesh(cl.positional()[1]);
  std::vector<TS::Point_to_point_map> maps;
  for (std::size_t i = 2; i < cl.positional().size(); ++i)
    maps.push_back(read_map(cl.positional()[i], source.number_of_vertices(), target.number_of_vertices()));
  const auto source_points = read_vts(truth[0], source.number_of_vertices());
  const auto target_points = read_vts(truth[1], target.number_of_vertices());
  std::vector<std::size_t> symmetric;
  if (cl.has("--sym")) symmetric = read_vts(cl.value("--sym", ""), target.number_of_vertices());
  if (target_points.size() != source_points.size() || (!symmetric.empty() && symmetric.size() != source_points.size()))
    throw Usage_error("the ground-truth files have different numbers of points (" +
                      std::to_string(source_points.size()) + ", " + std::to_string(target_points.size()) +
                      (symmetric.empty() ? "" : ", " + std::to_string(symmetric.size())) + ")");
  const std::string distance = cl.value("--distance", "unfolded") == "unfolded"
                                   ? std::string("unfolded")
                                   : distance_option(cl, {"unfolded", "dijkstra", "exact", "heat"});
  // Opened before the evaluation, so that a path that cannot be written fails
  // before any result is printed.
  std::unique_ptr<Output_file> curve_file;
  if (cl.has("--curve")) curve_file.reset(new Output_file(cl.value("--curve", "")));
  std::vector<TS::Map_errors> errors;
  if (distance == "exact")
    errors = TS::evaluate_maps(target, maps, source_points, target_points, symmetric,
                               TS::parameters::distance_backend(TS::Exact_geodesic_distance()));
  else if (distance == "heat")
    errors = TS::evaluate_maps(target, maps, source_points, target_points, symmetric,
                               TS::parameters::distance_backend(TS::Heat_method_distance<>()));
  else if (distance == "dijkstra")
    errors = TS::evaluate_maps(target, maps, source_points, target_points, symmetric,
                               TS::parameters::distance_backend(TS::Dijkstra_distance()));
  else
    errors = TS::evaluate_maps(target, maps, source_points, target_points, symmetric);
  std::vector<double> radii;
  for (int i = 0; i <= 100; ++i) radii.push_back(0.0025 * i);
  std::cout << "points: " << source_points.size() << '\n';
  std::vector<std::vector<double>> curves;
  for (std::size_t m = 0; m < maps.size(); ++m) {
    const auto strict = TS::cumulative_error_curve(errors[m].strict, {0.05, 0.1});
    const auto sym = TS::cumulative_error_curve(errors[m].symmetry_aware, {0.05, 0.1});
    std::printf("map %s: mean %.6g symmetry-aware %.6g; within 0.05: %.6g symmetry-aware %.6g; within 0.1: %.6g "
                "symmetry-aware %.6g\n",
                cl.positional()[m + 2].c_str(), mean(errors[m].strict), mean(errors[m].symmetry_aware), strict[0],
                sym[0], strict[1], sym[1]);
    const std::size_t unreachable = static_cast<std::size_t>(
        std::count_if(errors[m].strict.begin(), errors[m].strict.end(), [](double e) { return std::isinf(e); }));
    if (unreachable > 0)
      std::printf("map %s: %zu of %zu points have their image on another component of TARGET (an infinite error)\n",
                  cl.positional()[m + 2].c_str(), unreachable, errors[m].strict.size());
    curves.push_back(TS::cumulative_error_curve(errors[m].strict, radii));
    curves.push_back(TS::cumulative_error_curve(errors[m].symmetry_aware, radii));
  }
  std::cout.flush();
  if (curve_file) {
    Output_file& file = *curve_file;
    file.stream() << "r";
    for (std::size_t m = 0; m < maps.size(); ++m) file.stream() << ",strict" << m << ",sym" << m;
    file.stream() << '\n';
    for (std::size_t i = 0; i < radii.size(); ++i) {
      file.stream() << radii[i];
      for (const auto& c : curves) file.stream() << ',' << c[i];
      file.stream() << '\n';
    }
    file.commit();
  }
  return 0;
}

int run_learn_weights(const std::vector<std::string>& args)
{
  Command_line cl(args,
                  {"--output", "-o", "--basis-size", "--fmap-size", "--alpha", "--signature-dim", "--regularization",
                   "--cache"},
                  {"--help", "-h", "--without-signature", "--quiet"});
  if (print_help_if_asked(cl, learn_help)) return 0;
  const auto start = std::chrono::steady_clock::now();
  const std::string output = output_option(cl);
  if (output.empty()) throw Usage_error("--output W is needed");
  const std::vector<std::string>& files = cl.positional();
  if (files.empty() || files.size() % 4 != 0)
    throw Usage_error("training pairs are given as SRC TGT SRC.vts TGT.vts, four files each (" +
                      std::to_string(files.size()) + " given; see --help)");
  const TS::Matching_parameters p = matching_parameters(cl);
  const double regularization = cl.non_negative_number("--regularization", 0.02);
  const bool quiet = cl.has("--quiet");
  const std::string cache_dir = cl.value("--cache", "");

  // Every mesh and ground-truth file is read and checked before the first
  // (costly) shape is prepared, so that a bad file fails at once.
  std::map<std::string, Mesh> meshes;
  for (std::size_t i = 0; i < files.size(); i += 4)
    for (std::size_t j = i; j < i + 2; ++j)
      if (!meshes.count(files[j])) meshes.emplace(files[j], read_matching_mesh(files[j], p));
  std::vector<TS::Matching_training_pair> pairs;
  for (std::size_t i = 0; i < files.size(); i += 4) {
    TS::Matching_training_pair pair;
    pair.source_points = read_vts(files[i + 2], meshes.at(files[i]).number_of_vertices());
    pair.target_points = read_vts(files[i + 3], meshes.at(files[i + 1]).number_of_vertices());
    if (pair.source_points.size() != pair.target_points.size())
      throw Usage_error("the ground-truth files " + files[i + 2] + " and " + files[i + 3] +
                        " have different numbers of points (" + std::to_string(pair.source_points.size()) + ", " +
                        std::to_string(pair.target_points.size()) + ")");
    // The functional map of a pair is fitted to its correspondences: fewer
    // distinct points than its size on either side leave it undetermined.
    for (const std::vector<std::size_t>* side : {&pair.source_points, &pair.target_points}) {
      const std::size_t distinct = std::set<std::size_t>(side->begin(), side->end()).size();
      if (distinct < static_cast<std::size_t>(p.fmap_size))
        throw Usage_error("the ground truth " + files[i + (side == &pair.source_points ? 2 : 3)] + " gives " +
                          std::to_string(distinct) + (distinct == 1 ? " distinct vertex" : " distinct vertices") +
                          ", fewer than --fmap-size " + std::to_string(p.fmap_size) + " (the map would be undetermined)");
    }
    pairs.push_back(std::move(pair));
  }
  std::map<std::string, TS::Matching_shape> shapes;
  for (std::size_t i = 0; i < files.size(); i += 4)
    for (std::size_t j = i; j < i + 2; ++j)
      if (!shapes.count(files[j]))
        shapes.emplace(files[j], shape_of(files[j], meshes.at(files[j]), p, cache_dir, quiet, j == i ? "source" : "target"));
  for (std::size_t i = 0; i < files.size(); i += 4) {
    pairs[i / 4].source = &shapes.at(files[i]);
    pairs[i / 4].target = &shapes.at(files[i + 1]);
  }
  const auto learning = std::chrono::steady_clock::now();
  // A data error (rank-deficient correspondences, a degenerate pair) refuses
  // the input: it reaches main as std::invalid_argument, exit status 1.
  const TS::Probe_weight_learning_result result = TS::learn_probe_weights(pairs, p, regularization);
  write_probe_weights(output, p, result.weights);
  if (!quiet)
    std::cout << pairs.size() << " training pairs, " << result.weights.size() << " weights: objective "
              << result.initial_loss << " at unit weights, " << result.final_loss << " learned, "
              << result.iterations << " iterations in " << seconds_since(learning) << " s; total "
              << seconds_since(start) << " s\n";
  return 0;
}

} // namespace toposig
