// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

// `toposig features`, `train`, `label` and `evaluate`: supervised labeling and
// segmentation of meshes (the paper's Section 5.2, after Kalogerakis et al. 2010).

#include "Array_io.h"
#include "Command_line.h"
#include "Progress.h"
#include "Commands.h"
#include "Face_features.h"
#include "Labeling_model.h"
#include "Mesh_io.h"
#include "Output_file.h"
#include "Signature_radii.h"
#include "Splitmix64.h"
#include "Xgboost_classifier.h"

#include <CGAL/Topological_signatures_3/Segmentation/crf_face_labeling.h>
#include <CGAL/Topological_signatures_3/Segmentation/knn_face_labeling.h>
#include <CGAL/Topological_signatures_3/Segmentation/segmentation_evaluation.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <numeric>
#include <sstream>

namespace toposig {

namespace TS = CGAL::Topological_signatures_3;

namespace {

const char* features_help =
    "usage: toposig features MESH [MESH ...] [--cache DIR] [--vertex-signatures FILE.npy]\n"
    "                        [--without-signature] [--without-hks] [--signature-dim D] [--signature-values V]\n"
    "                        [--signature-radii LIST] [-o FILE.npy] [--names] [--threads N] [--quiet]\n"
    "\n"
    "Computes the per-face features of `train` and `label` (and keeps them in the\n"
    "cache folder, where those commands find them): the classical descriptors\n"
    "(shape diameter function, curvatures and PCA at several scales, average\n"
    "geodesic distance) and the topological signature of each face (mean of its\n"
    "vertices' signatures: eccentricity and D pair terms, raw distances divided\n"
    "by the mean eccentricity of the mesh; by default each of these columns then\n"
    "replaced by its area quantile on the mesh).  Triangle meshes only.\n"
    "\n"
    "  --cache DIR     folder of the cached features (created if needed)\n"
    "  --vertex-signatures F  the vertex signatures computed earlier by\n"
    "                  `toposig signatures MESH --dim 21 --ecc --no-log -o F.npy`\n"
    "                  (one MESH only, default Dijkstra distances): checked for\n"
    "                  shape and range, 4 rows recomputed and compared, and with\n"
    "                  --cache stored in place of the computed ones for later runs\n"
    "  --without-signature  classical features only\n"
    "  --without-hks   no heat kernel signature (by default among the classical\n"
    "                  features: 8 times, from 100 eigenpairs of the Laplace-Beltrami\n"
    "                  operator of the mesh scaled to unit area; face: mean of its\n"
    "                  vertices)\n"
    "  --signature-dim D  signature pair terms kept (default 10, at most 20)\n"
    "  --signature-values V  quantiles (default: each signature column as the\n"
    "                  fraction of the mesh's area where it is smaller, columns\n"
    "                  sig_ecc_q, sig_0_q ...) or raw (sig_ecc, sig_0 ...)\n"
    "  --signature-radii LIST  the signatures kept, separated by commas (default\n"
    "                  global): global, that of the whole mesh; a number r in\n"
    "                  (0, 1000], the local signature of each vertex's geodesic\n"
    "                  ball of radius R = r times the mesh's mean eccentricity (the\n"
    "                  vector of the diagram of min(f_x, R)): D pair terms, columns\n"
    "                  sig@r_0_q ...  The local radii come out of the diagrams of\n"
    "                  the global signatures, kept in memory; when those come\n"
    "                  from the cache, out of one more pass over the diagrams\n"
    "  -o FILE.npy     the feature matrix (faces x features, float64; one MESH only)\n"
    "  --names         print the feature names, one per line\n"
    "  --threads N     threads of the signature computation (default 0: all cores)\n"
    "  --quiet         no timing lines on standard error\n";

const char* train_help =
    "usage: toposig train --output MODEL [--without-signature] [--without-hks]\n"
    "                     [--classifier forest|xgboost|knn] [--knn-metric M]\n"
    "                     [--signature-dim D] [--signature-values V] [--signature-radii LIST] [--cache DIR]\n"
    "                     [--samples-per-shape N]\n"
    "                     [--trees T | --rounds R]\n"
    "                     [--smoothness L | --smoothness-grid L1,L2,...] [--segmentations DIR]\n"
    "                     [--threads N] [--quiet] MESH LABELS [MESH LABELS ...]\n"
    "\n"
    "Trains a face labeler from meshes and their per-face labels (LABELS: one\n"
    "whole number from 0 to 1023 per line and face, in the face order of MESH, as\n"
    "the .lab files of the Princeton benchmark).  forest (default): a random\n"
    "forest (XGBoost's random-forest mode) gives label probabilities from the\n"
    "classical features plus the signature (or the classical ones alone with\n"
    "--without-signature); `label` then smooths them with a CRF whose weight is\n"
    "chosen here by leave-one-shape-out on the training meshes (the weight of\n"
    "the grid with the lowest mean Rand index error).  xgboost: the same with\n"
    "gradient-boosted trees instead of the forest.  knn: the paper's baseline,\n"
    "the majority label of the 100 nearest training faces in signature space, no\n"
    "smoothing.\n"
    "\n"
    "  --output MODEL  the model file (records labels, features and options)\n"
    "  --without-signature  classical features only\n"
    "  --without-hks   no heat kernel signature (see toposig features --help)\n"
    "  --classifier C  forest (default: a random forest), xgboost (boosted trees)\n"
    "                  or knn\n"
    "  --knn-metric M  knn only: chebyshev (default: the infinity norm, as in the\n"
    "                  paper) or euclidean\n"
    "  --signature-dim D  signature pair terms (default 10, at most 20)\n"
    "  --signature-values V  quantiles (default) or raw (see toposig features --help)\n"
    "  --signature-radii LIST  global (default) and/or local signatures of geodesic\n"
    "                  balls (see toposig features --help)\n"
    "  --cache DIR     folder of cached features (see toposig features)\n"
    "  --samples-per-shape N  training faces drawn per mesh, at random with a fixed\n"
    "                  seed (default 6000; all faces when fewer)\n"
    "  --trees T       forest only: trees per label (default 100, of depth 12, each\n"
    "                  on 63 % of the faces and sqrt(features) features per split;\n"
    "                  the leave-one-out models: half, at least 10, at most T)\n"
    "  --rounds R      xgboost only: boosting rounds (default 60; the leave-one-out\n"
    "                  models: half, at least 10, at most R)\n"
    "  --smoothness L  the CRF weight, instead of choosing it\n"
    "  --smoothness-grid L1,...  the weights tried (default 0,0.02,0.05,0.1,0.2,0.5;\n"
    "                  with one training shape: 0, unless --smoothness is given)\n"
    "  --segmentations DIR  choose the CRF weight against the segmentations of the\n"
    "                  training meshes instead of their label segments: for\n"
    "                  MESH = .../NAME.off, the files DIR/NAME.seg and DIR/NAME_*.seg\n"
    "                  (one segment id per face and line, the Princeton benchmark's\n"
    "                  human segmentations); every training mesh needs one\n"
    "  --threads N     threads (default 0: all cores)\n"
    "  --quiet         no progress on standard error\n";

const char* label_help =
    "usage: toposig label MODEL MESH --output LABELS [--cache DIR] [--smoothness L] [--no-crf]\n"
    "                     [--probabilities FILE.npy] [--threads N] [--quiet]\n"
    "\n"
    "Labels every face of MESH with MODEL (from toposig train): one label per\n"
    "line, in the face order, with the label indices of the training files.\n"
    "\n"
    "  --output LABELS the label file\n"
    "  --cache DIR     folder of cached features (see toposig features)\n"
    "  --smoothness L  the CRF weight instead of the model's\n"
    "  --no-crf        the most probable label of each face, no smoothing\n"
    "  --probabilities F  also write the classifier's probabilities (faces x labels, NPY)\n"
    "  --threads N     threads (default 0: all cores)\n"
    "  --quiet         no progress on standard error\n";

const char* evaluate_help =
    "usage: toposig evaluate MESH LABELS [--truth LABELS] [--seg SEG ...]\n"
    "\n"
    "Measures a face labeling: `accuracy`, the area-weighted fraction of faces\n"
    "whose label is the --truth one; `rand_index_error`, 1 - Rand index (Chen et\n"
    "al. 2009) between the segments of LABELS (connected components of equal\n"
    "label) and each --seg segmentation (one segment id per face and line), their\n"
    "mean; with --truth and no --seg, against the segments of the truth.\n"
    "\n"
    "  --truth LABELS  the true labels\n"
    "  --seg SEG ...   segmentations (every file after --seg, up to the next option)\n";

// A deterministic generator (the same draws on every platform, unlike the
// standard distributions).
struct Random
{
  std::uint64_t state;
  std::uint64_t next() { return splitmix64(state); }
};

// `count` distinct face ids out of `n`, sorted (all when n <= count).
std::vector<std::size_t> sample_faces(std::size_t n, std::size_t count, std::uint64_t seed)
{
  std::vector<std::size_t> ids(n);
  std::iota(ids.begin(), ids.end(), std::size_t(0));
  if (n <= count) return ids;
  Random random{seed};
  for (std::size_t i = 0; i < count; ++i) std::swap(ids[i], ids[i + random.next() % (n - i)]);
  ids.resize(count);
  std::sort(ids.begin(), ids.end());
  return ids;
}

Feature_options feature_options(const Command_line& cl)
{
  Feature_options o;
  o.with_signature = !cl.has("--without-signature");
  o.with_hks = !cl.has("--without-hks");
  o.signature_dim = static_cast<std::size_t>(cl.integer("--signature-dim", 10, 1, cached_signature_terms));
  const std::string values = cl.value("--signature-values", "quantiles");
  if (values != "quantiles" && values != "raw")
    throw Usage_error("--signature-values must be quantiles or raw, not \"" + values + "\"");
  o.signature_quantiles = values == "quantiles";
  if (cl.has("--signature-values") && !o.with_signature)
    throw Usage_error("--signature-values and --without-signature both given: there is no signature to scale");
  if (cl.has("--signature-dim") && !o.with_signature)
    throw Usage_error("--signature-dim and --without-signature both given: there is no signature to cut");
  if (cl.has("--signature-radii")) {
    if (!o.with_signature)
      throw Usage_error("--signature-radii and --without-signature both given: there is no signature to localise");
    o.signature_radii = parse_signature_radii(cl.value("--signature-radii", ""), "--signature-radii");
  }
  o.threads = static_cast<int>(cl.integer("--threads", 0, 0, 1024));
  o.cache_dir = cl.value("--cache", "");
  o.quiet = cl.has("--quiet");
  return o;
}

std::vector<double> parse_number_list(const std::string& text, const std::string& what)
{
  if (text.empty()) throw Usage_error(what + " is empty");
  std::vector<double> values;
  for (const std::string& item : comma_separated_items(text)) {
    std::size_t used = 0;
    double x = -1;
    try {
      x = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != item.size() || !(x >= 0) || !std::isfinite(x))
      throw Usage_error(what + " must be non-negative numbers separated by commas");
    if (std::find(values.begin(), values.end(), x) != values.end())
      throw Usage_error(what + " lists " + item + " twice");
    values.push_back(x);
  }
  return values;
}

struct Training_shape
{
  std::string mesh_path;
  Face_features features;
  std::vector<std::size_t> labels;
  std::vector<std::size_t> sample; // the faces used for training
  std::vector<std::vector<std::size_t> > segmentations; // what the CRF weight is chosen against, if given
};

// The segmentations of `mesh_path` in `dir`: NAME.seg and NAME_*.seg for
// .../NAME.off, in the order of their names.
std::vector<std::vector<std::size_t> > read_segmentations_of(const std::string& mesh_path, const std::string& dir,
                                                             std::size_t faces)
{
  namespace fs = std::filesystem;
  const std::string stem = fs::path(mesh_path).stem().string();
  std::error_code error;
  if (!fs::is_directory(dir, error)) throw Usage_error("--segmentations " + dir + ": not a folder");
  std::vector<std::string> files;
  for (const fs::directory_entry& e : fs::directory_iterator(dir, error)) {
    const std::string name = e.path().filename().string();
    const bool named = name == stem + ".seg" ||
                       (name.size() > stem.size() + 5 && name.compare(0, stem.size() + 1, stem + "_") == 0 &&
                        name.compare(name.size() - 4, 4, ".seg") == 0);
    if (named) files.push_back(e.path().string());
  }
  if (error) throw Usage_error("--segmentations " + dir + ": cannot list the folder (" + error.message() + ")");
  if (files.empty())
    throw Usage_error("--segmentations " + dir + ": no " + stem + ".seg nor " + stem + "_*.seg for " + mesh_path);
  std::sort(files.begin(), files.end());
  std::vector<std::vector<std::size_t> > result;
  for (const std::string& f : files) result.push_back(read_face_segments(f, faces));
  return result;
}

std::vector<float> rows_of(const Training_shape& s, const std::vector<std::size_t>& faces)
{
  std::vector<float> out;
  out.reserve(faces.size() * s.features.columns);
  for (std::size_t f : faces)
    for (std::size_t c = 0; c < s.features.columns; ++c)
      out.push_back(static_cast<float>(s.features.values[f * s.features.columns + c]));
  return out;
}

// Trains on every `stride`-th face of the samples of `shapes` (the samples
// are random, so a stride keeps a random subset).
std::string train_xgboost(const std::vector<const Training_shape*>& shapes, std::size_t label_count,
                          const Xgboost_parameters& parameters, std::size_t stride = 1)
{
  std::vector<float> x, y;
  std::size_t columns = 0;
  for (const Training_shape* s : shapes) {
    std::vector<std::size_t> faces;
    for (std::size_t i = 0; i < s->sample.size(); i += stride) faces.push_back(s->sample[i]);
    const std::vector<float> rows = rows_of(*s, faces);
    x.insert(x.end(), rows.begin(), rows.end());
    for (std::size_t f : faces) y.push_back(static_cast<float>(s->labels[f]));
    columns = s->features.columns;
  }
  return xgboost_train(x, columns, y, label_count, parameters);
}

std::vector<double> all_face_rows(const Face_features& features)
{
  return features.values;
}

std::vector<float> as_float(const std::vector<double>& values)
{
  return std::vector<float>(values.begin(), values.end());
}

TS::Face_adjacency adjacency_of(const Face_features& f)
{
  TS::Face_adjacency a;
  a.edges = f.adjacency;
  a.weights = f.adjacency_weights;
  a.face_areas = f.face_areas;
  return a;
}

} // namespace

int run_features(const std::vector<std::string>& args)
{
  const Command_line cl(args,
                        {"--cache", "--vertex-signatures", "--signature-dim", "--signature-values", "--signature-radii",
                         "-o", "--threads"},
                        {"--without-signature", "--without-hks", "--names", "--quiet", "--help", "-h"});
  if (print_help_if_asked(cl, features_help)) return 0;
  const Feature_options options = feature_options(cl);
  if (cl.has("--names")) {
    for (const std::string& n : face_feature_names(options)) std::cout << n << '\n';
    if (cl.positional().empty()) return 0;
  }
  if (cl.positional().empty()) throw Usage_error("give at least one MESH (see --help)");
  if ((cl.has("-o") || cl.has("--vertex-signatures")) && cl.positional().size() != 1)
    throw Usage_error("-o and --vertex-signatures take one MESH");
  if (cl.has("--vertex-signatures") && cl.has("--without-signature"))
    throw Usage_error("--vertex-signatures and --without-signature both given: the signatures would be ignored");
  for (const std::string& path : cl.positional()) {
    const Mesh mesh = read_mesh(path);
    require_vertices_and_edges(mesh, path);
    // Opened before the computation, so that a path that cannot be written fails at once.
    std::unique_ptr<Output_file> out;
    if (cl.has("-o")) out.reset(new Output_file(cl.value("-o", "")));
    const auto start = std::chrono::steady_clock::now();
    const Face_features f = compute_face_features(mesh, path, options, cl.value("--vertex-signatures", ""));
    if (!options.quiet)
      std::cerr << path << ": " << mesh.number_of_faces() << " faces, " << f.columns << " features in "
                << seconds_since(start) << " s\n";
    if (out) {
      write_npy(out->stream(), f.values, f.columns);
      out->commit();
    }
  }
  return 0;
}

int run_train(const std::vector<std::string>& args)
{
  const Command_line cl(args,
                        {"--output", "-o", "--classifier", "--knn-metric", "--signature-dim", "--signature-values",
                         "--signature-radii", "--cache",
                         "--samples-per-shape", "--rounds", "--trees", "--smoothness", "--smoothness-grid", "--segmentations",
                         "--threads"},
                        {"--without-signature", "--without-hks", "--quiet", "--help", "-h"});
  if (print_help_if_asked(cl, train_help)) return 0;
  const std::string output = output_option(cl);
  if (output.empty()) throw Usage_error("--output MODEL is required");
  const std::vector<std::string>& files = cl.positional();
  if (files.empty() || files.size() % 2 != 0) throw Usage_error("give pairs of MESH LABELS (see --help)");
  Labeling_model model;
  // The forest by default: on the Princeton benchmark it gave the lowest error
  // (mean Rand index error 11.77 against boosting's 12.54, segmentation.md).
  model.classifier = cl.value("--classifier", "forest");
  if (!known_classifier(model.classifier))
    throw Usage_error("--classifier must be forest, xgboost or knn, not \"" + model.classifier + "\"");
  if (cl.has("--rounds") && model.classifier != "xgboost")
    throw Usage_error("--rounds is for --classifier xgboost (boosting rounds: the default forest takes --trees)");
  if (cl.has("--trees") && model.classifier != "forest") throw Usage_error("--trees is for --classifier forest (the default)");
  model.features = feature_options(cl);
  if (model.classifier == "knn") {
    if (cl.has("--without-signature")) throw Usage_error("the knn classifier works on the signature: no --without-signature");
    if (cl.has("--without-hks"))
      throw Usage_error("--without-hks is for --classifier forest or xgboost (knn uses the signature alone)");
    model.features.with_hks = false;
    model.features.with_classical = false;
    if (cl.has("--smoothness") || cl.has("--smoothness-grid") || cl.has("--segmentations"))
      throw Usage_error("the knn classifier has no CRF smoothness");
    model.knn_metric = cl.value("--knn-metric", "chebyshev");
    if (model.knn_metric != "chebyshev" && model.knn_metric != "euclidean")
      throw Usage_error("--knn-metric must be chebyshev or euclidean, not \"" + model.knn_metric + "\"");
  } else if (cl.has("--knn-metric")) {
    throw Usage_error("--knn-metric is for --classifier knn");
  }
  if (cl.has("--smoothness") && cl.has("--smoothness-grid")) throw Usage_error("--smoothness and --smoothness-grid exclude each other");
  if (cl.has("--smoothness") && cl.has("--segmentations"))
    throw Usage_error("--segmentations serve to choose the CRF weight, which --smoothness gives: not both");
  model.feature_names = face_feature_names(model.features);
  const std::size_t per_shape = static_cast<std::size_t>(cl.integer("--samples-per-shape", 6000, 1, 100000000));
  Xgboost_parameters xgb = model.classifier == "forest" ? random_forest(static_cast<int>(cl.integer("--trees", 100, 1, 10000)))
                                                          : Xgboost_parameters();
  if (model.classifier == "xgboost") xgb.rounds = static_cast<int>(cl.integer("--rounds", 60, 1, 100000));
  xgb.threads = model.features.threads;
  const std::vector<double> grid =
      cl.has("--smoothness") ? std::vector<double>{cl.non_negative_number("--smoothness", 0)}
                             : parse_number_list(cl.value("--smoothness-grid", "0,0.02,0.05,0.1,0.2,0.5"), "--smoothness-grid");

  if ((cl.has("--smoothness-grid") || cl.has("--segmentations")) && files.size() == 2 && model.classifier != "knn")
    throw Usage_error(std::string(cl.has("--smoothness-grid") ? "--smoothness-grid" : "--segmentations") +
                      " needs two training shapes or more (the weight is chosen by leaving one out); give --smoothness W for one");
  std::vector<Training_shape> shapes(files.size() / 2);
  // Every mesh and label file is read and checked before the first (costly) features.
  std::vector<Mesh> meshes(shapes.size());
  for (std::size_t i = 0; i < shapes.size(); ++i) {
    Training_shape& s = shapes[i];
    s.mesh_path = files[2 * i];
    meshes[i] = read_mesh(s.mesh_path);
    require_vertices_and_edges(meshes[i], s.mesh_path);
    // One classifier output per label value: the values must be small.
    s.labels = read_face_labels(files[2 * i + 1], meshes[i].number_of_faces(), max_label_count - 1);
    if (cl.has("--segmentations"))
      s.segmentations = read_segmentations_of(s.mesh_path, cl.value("--segmentations", ""), meshes[i].number_of_faces());
  }
  for (std::size_t i = 0; i < shapes.size(); ++i) {
    Training_shape& s = shapes[i];
    const Mesh mesh = std::move(meshes[i]);
    s.features = compute_face_features(mesh, s.mesh_path, model.features);
    s.sample = sample_faces(mesh.number_of_faces(), per_shape, 1000 + i);
    for (std::size_t l : s.labels) model.label_count = (std::max)(model.label_count, l + 1);
  }
  const auto start = std::chrono::steady_clock::now();
  if (model.classifier == "knn") {
    std::vector<double> rows;
    std::vector<std::size_t> labels;
    for (const Training_shape& s : shapes)
      for (std::size_t f : s.sample) {
        rows.insert(rows.end(), s.features.values.begin() + f * s.features.columns,
                    s.features.values.begin() + (f + 1) * s.features.columns);
        labels.push_back(s.labels[f]);
      }
    model.payload = pack_knn_payload(rows, model.feature_names.size(), labels);
  } else {
    // The CRF weight: leave one training shape out, label it with a model of
    // the others (half the faces and rounds or trees), keep the weight of the grid with the lowest mean Rand index
    // error against its labels' segments (or, with --segmentations, the mean
    // error against its segmentations, as the benchmark scores).
    model.smoothness = grid.front();
    if (grid.size() > 1 && shapes.size() > 1) {
      std::vector<double> error(grid.size(), 0.);
      for (std::size_t out = 0; out < shapes.size(); ++out) {
        std::vector<const Training_shape*> others;
        for (std::size_t i = 0; i < shapes.size(); ++i)
          if (i != out) others.push_back(&shapes[i]);
        // Half the faces and half the rounds or trees (not below 10 nor above
        // R or T): the weight is chosen on models a quarter as costly as the
        // final one, which leaves its choice nearly unchanged.
        auto halved = [](int n) { return (std::max)((std::min)(10, n), n / 2); };
        Xgboost_parameters half = xgb;
        half.rounds = halved(xgb.rounds);
        half.forest_trees = halved(xgb.forest_trees);
        const std::string fold = train_xgboost(others, model.label_count, half, 2);
        const Training_shape& s = shapes[out];
        const std::vector<double> p = xgboost_predict(fold, as_float(all_face_rows(s.features)), s.features.columns,
                                                      model.label_count, xgb.threads);
        const TS::Face_adjacency adjacency = adjacency_of(s.features);
        // What the labeling is scored against: the segmentations, or the segments of the labels.
        const std::vector<std::vector<std::size_t> > label_segments =
            s.segmentations.empty() ? std::vector<std::vector<std::size_t> >{TS::label_connected_components(s.labels, s.features.adjacency)}
                                    : std::vector<std::vector<std::size_t> >{};
        const std::vector<std::vector<std::size_t> >& references = s.segmentations.empty() ? label_segments : s.segmentations;
        for (std::size_t g = 0; g < grid.size(); ++g) {
          const std::vector<std::size_t> labels = TS::crf_face_labeling(p, model.label_count, adjacency, grid[g]);
          const std::vector<std::size_t> segments = TS::label_connected_components(labels, s.features.adjacency);
          error[g] += TS::mean_rand_index_error(segments, references) / double(shapes.size());
        }
        if (!model.features.quiet)
          std::cerr << "toposig train: fold " << out + 1 << "/" << shapes.size() << " done (" << seconds_since(start)
                    << " s)\n";
      }
      std::size_t best = 0;
      for (std::size_t g = 1; g < grid.size(); ++g)
        if (error[g] < error[best]) best = g;
      model.smoothness = grid[best];
      if (!model.features.quiet) {
        std::cerr << "toposig train: smoothness";
        for (std::size_t g = 0; g < grid.size(); ++g) std::cerr << ' ' << grid[g] << ":" << error[g];
        std::cerr << " -> " << model.smoothness << '\n';
      }
    }
    std::vector<const Training_shape*> all;
    for (const Training_shape& s : shapes) all.push_back(&s);
    model.payload = train_xgboost(all, model.label_count, xgb);
  }
  if (!model.features.quiet) std::cerr << "toposig train: trained in " << seconds_since(start) << " s\n";
  write_model(output, model);
  return 0;
}

int run_label(const std::vector<std::string>& args)
{
  const Command_line cl(args, {"--output", "-o", "--cache", "--smoothness", "--probabilities", "--threads"},
                        {"--no-crf", "--quiet", "--help", "-h"});
  if (print_help_if_asked(cl, label_help)) return 0;
  if (cl.positional().size() != 2) throw Usage_error("give MODEL and MESH (see --help)");
  const std::string output = output_option(cl);
  if (output.empty()) throw Usage_error("--output LABELS is required");
  if (cl.has("--no-crf") && cl.has("--smoothness")) throw Usage_error("--no-crf and --smoothness exclude each other");
  Labeling_model model = read_model(cl.positional()[0]);
  // Said before the (costly) features: a kNN model votes, with no CRF.
  if (model.classifier == "knn")
    for (const char* option : {"--smoothness", "--probabilities", "--no-crf"})
      if (cl.has(option))
        throw Usage_error(std::string(option) + " is for the forest and xgboost classifiers: a knn model has no "
                                                "probabilities and no CRF");
  const std::string path = cl.positional()[1];
  const Mesh mesh = read_mesh(path);
  require_vertices_and_edges(mesh, path);
  Feature_options options = model.features;
  options.threads = static_cast<int>(cl.integer("--threads", 0, 0, 1024));
  options.cache_dir = cl.value("--cache", "");
  options.quiet = cl.has("--quiet");
  if (face_feature_names(options) != model.feature_names)
    throw Usage_error(cl.positional()[0] + ": the model was trained on other features than this toposig computes "
                                           "(train it again with this version)");
  Output_file out(output);
  const Face_features features = compute_face_features(mesh, path, options);
  std::vector<std::size_t> labels;
  if (model.classifier == "knn") {
    const TS::Knn_index index(std::move(model.knn_rows), features.columns,
                              model.knn_metric == "chebyshev" ? TS::Knn_metric::chebyshev : TS::Knn_metric::euclidean);
    labels = TS::knn_labels(index, model.knn_labels, features.values, features.columns, model.neighbours);
  } else {
    const std::vector<double> p =
        xgboost_predict(model.payload, as_float(features.values), features.columns, model.label_count, options.threads);
    if (cl.has("--probabilities")) {
      Output_file probabilities(cl.value("--probabilities", ""));
      write_npy(probabilities.stream(), p, model.label_count);
      probabilities.commit();
    }
    const double smoothness =
        cl.has("--no-crf") ? 0. : cl.has("--smoothness") ? cl.non_negative_number("--smoothness", 0) : model.smoothness;
    labels = TS::crf_face_labeling(p, model.label_count, adjacency_of(features), smoothness);
  }
  for (std::size_t l : labels) out.stream() << l << '\n';
  out.commit();
  return 0;
}

int run_evaluate(const std::vector<std::string>& args)
{
  // --seg takes every file after it, up to the next option: split off first,
  // so that a stray argument before it is not taken for a segmentation.
  std::vector<std::string> rest, seg_files;
  bool seg_given = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const bool with_value = args[i].compare(0, 6, "--seg=") == 0;
    if (args[i] != "--seg" && !with_value) {
      rest.push_back(args[i]);
      continue;
    }
    if (seg_given) throw Usage_error("--seg given twice: give all the segmentations after one --seg");
    seg_given = true;
    if (with_value) seg_files.push_back(args[i].substr(6));
    while (i + 1 < args.size() && args[i + 1].compare(0, 1, "-") != 0) seg_files.push_back(args[++i]);
    if (seg_files.empty() || seg_files.front().empty()) throw Usage_error("--seg needs at least one segmentation file");
  }
  const Command_line cl(rest, {"--truth"}, {"--help", "-h"});
  if (print_help_if_asked(cl, evaluate_help)) return 0;
  const std::vector<std::string>& p = cl.positional();
  if (p.size() < 2) throw Usage_error("give MESH and LABELS (see --help)");
  if (p.size() > 2) throw Usage_error("unexpected argument " + p[2] + " (segmentations go after --seg)");
  if (!cl.has("--truth") && !seg_given) throw Usage_error("give --truth LABELS or --seg SEG ... to compare with");
  const Mesh mesh = read_mesh(p[0]);
  const std::size_t nf = mesh.number_of_faces();
  if (nf == 0) throw Usage_error(p[0] + ": the mesh has no faces");
  // The accuracy weighs the faces by their areas, which are those of triangles.
  if (!CGAL::is_triangle_mesh(mesh)) throw Usage_error(p[0] + ": evaluate needs a triangle mesh");
  const std::vector<std::size_t> labels = read_face_labels(p[1], nf);
  const TS::Face_adjacency adjacency = TS::face_adjacency(mesh);
  const std::vector<std::size_t> segments = TS::label_connected_components(labels, adjacency.edges);
  std::cout << "faces " << nf << '\n'
            << "segments " << (*std::max_element(segments.begin(), segments.end()) + 1) << '\n';
  std::cout << std::setprecision(6);
  if (cl.has("--truth")) {
    const std::vector<std::size_t> truth = read_face_labels(cl.value("--truth", ""), nf);
    std::cout << "accuracy " << TS::labeling_accuracy(labels, truth, adjacency.face_areas) << '\n';
    if (seg_files.empty())
      std::cout << "rand_index_error "
                << TS::rand_index_error(segments, TS::label_connected_components(truth, adjacency.edges)) << '\n';
  }
  if (!seg_files.empty()) {
    std::vector<std::vector<std::size_t> > references;
    for (const std::string& f : seg_files) references.push_back(read_face_segments(f, nf));
    std::cout << "rand_index_error " << TS::mean_rand_index_error(segments, references) << '\n'
              << "segmentations " << seg_files.size() << '\n';
  }
  return 0;
}

} // namespace toposig
