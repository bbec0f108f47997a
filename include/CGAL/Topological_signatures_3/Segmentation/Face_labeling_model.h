// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_TOPOLOGICAL_SIGNATURES_3_SEGMENTATION_FACE_LABELING_MODEL_H
#define CGAL_TOPOLOGICAL_SIGNATURES_3_SEGMENTATION_FACE_LABELING_MODEL_H

/// \file Face_labeling_model.h
/// A trained face labeler and its file: a text header that records what the
/// labeling must reproduce (classifier, label count, the features' options,
/// names and definitions, CRF weight, a checksum), then the classifier's bytes.

#include <CGAL/Topological_signatures_3/Segmentation/Face_feature_options.h>
#include <CGAL/Topological_signatures_3/Segmentation/Invalid_face_labeling_model.h>
#include <CGAL/Topological_signatures_3/Segmentation/internal/xgboost_model_check.h>
#include <CGAL/Topological_signatures_3/Segmentation/knn_face_labeling.h>
#include <CGAL/Topological_signatures_3/internal/fnv1a.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <istream>
#include <ostream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Topological_signatures_3 {

/// \ingroup PkgTopologicalSignatures3Segmentation
/// Label values go from 0 to `max_face_label_count - 1`: a classifier has one
/// output per label value, so a stray huge value would cost time and memory in
/// proportion (part labels are small indices, as in the benchmark's files).
constexpr std::size_t max_face_label_count = 1024;

/// \ingroup PkgTopologicalSignatures3Segmentation
/// The classifiers of a face labeler.
enum class Face_classifier
{
  random_forest,     ///< XGBoost's random-forest mode, then the CRF (`crf_face_labeling()`); the default
  boosted_trees,     ///< XGBoost's gradient-boosted trees, then the CRF
  nearest_neighbours ///< the paper's baseline: the majority label of the nearest training faces, no CRF
};

/// \ingroup PkgTopologicalSignatures3Segmentation
/// The name of a classifier in model files and on the command line:
/// `forest`, `xgboost` or `knn`.
inline std::string face_classifier_name(Face_classifier c)
{
  return c == Face_classifier::random_forest ? "forest" : c == Face_classifier::boosted_trees ? "xgboost" : "knn";
}

/// \ingroup PkgTopologicalSignatures3Segmentation
/// The classifier of a name of `face_classifier_name()`; throws `std::invalid_argument` for another.
inline Face_classifier face_classifier_from_name(const std::string& name)
{
  for (Face_classifier c :
       {Face_classifier::random_forest, Face_classifier::boosted_trees, Face_classifier::nearest_neighbours})
    if (face_classifier_name(c) == name) return c;
  throw std::invalid_argument("unknown classifier \"" + name + "\" (forest, xgboost or knn)");
}

/// \ingroup PkgTopologicalSignatures3Segmentation
/// A trained face labeler (`train_face_labeling_model()`), applied by
/// `label_faces()`, saved by `write_face_labeling_model()` and read back by
/// `read_face_labeling_model()`.
struct Face_labeling_model
{
  Face_classifier classifier = Face_classifier::random_forest;
  std::size_t label_count = 0;             ///< labels are `0 ... label_count - 1`
  Face_feature_options features;           ///< what the features are made of
  std::vector<std::string> feature_names;  ///< `face_feature_names(features)` when trained
  double smoothness = 0;                   ///< the CRF weight (forest and boosted trees)
  std::size_t neighbours = 100;            ///< nearest neighbours only: how many vote
  Knn_metric knn_metric = Knn_metric::euclidean; ///< nearest neighbours only (training sets it; version 1 files had no other)
  std::string payload;                     ///< XGBoost's model bytes, or the training faces of the kNN
  /// The nearest neighbours' training faces, unpacked from `payload` (row-major) with their labels.
  std::vector<double> knn_rows;
  std::vector<std::size_t> knn_labels;
  /// Not saved: the CRF weights tried when training and their leave-one-out
  /// mean Rand index errors (empty when the weight was given).
  std::vector<std::pair<double, double> > smoothness_errors;
};

namespace internal {

// The version of the file format; every earlier one is still read.  A file
// records the definitions of its features (so that a model is not applied to
// features computed otherwise) and its payload's checksum (a corrupt XGBoost
// model can crash or hang XGBoost's loader).  Fields that older files lack take
// the meaning they had: raw signature values up to version 3, the global
// signature alone up to 4, no recorded definitions before 6.
constexpr int face_labeling_model_version = 6;
constexpr const char* face_labeling_model_magic = "toposig-labeling-model ";

inline std::string joined(const std::vector<std::string>& names)
{
  std::string s;
  for (const std::string& n : names) s += (s.empty() ? "" : ",") + n;
  return s;
}

inline void put_u64(std::string& out, std::uint64_t x)
{
  for (int i = 0; i < 8; ++i) out.push_back(static_cast<char>((x >> (8 * i)) & 0xFF));
}

inline std::uint64_t get_u64(const std::string& in, std::size_t& at)
{
  if (at + 8 > in.size()) throw Invalid_face_labeling_model("the model's kNN data is truncated");
  std::uint64_t x = 0;
  for (int i = 7; i >= 0; --i) x = (x << 8) | static_cast<unsigned char>(in[at + i]);
  at += 8;
  return x;
}

// The kNN payload: the count of training faces, the columns, the rows (IEEE
// doubles) and the labels, little-endian 64-bit words.
inline std::string pack_knn_payload(const std::vector<double>& rows, std::size_t columns,
                                    const std::vector<std::size_t>& labels)
{
  std::string out;
  put_u64(out, labels.size());
  put_u64(out, columns);
  for (double x : rows) {
    std::uint64_t bits;
    std::memcpy(&bits, &x, 8);
    put_u64(out, bits);
  }
  for (std::size_t l : labels) put_u64(out, l);
  return out;
}

inline void unpack_knn_payload(const std::string& payload, std::size_t columns, std::vector<double>& rows,
                               std::vector<std::size_t>& labels)
{
  std::size_t at = 0;
  const std::uint64_t count = get_u64(payload, at), c = get_u64(payload, at);
  if (c != columns)
    throw Invalid_face_labeling_model("the model's kNN data has " + std::to_string(c) + " columns, its features " +
                                      std::to_string(columns));
  if (count == 0) throw Invalid_face_labeling_model("the model's kNN data has no training face");
  if (count > payload.size() / 8 / (columns + 1) || payload.size() != 16 + 8 * count * (columns + 1))
    throw Invalid_face_labeling_model("the model's kNN data has a bad size");
  rows.resize(count * columns);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const std::uint64_t bits = get_u64(payload, at);
    std::memcpy(&rows[i], &bits, 8);
    // Files of version 2 have no checksum: a NaN would silently never be a neighbour.
    if (!std::isfinite(rows[i]))
      throw Invalid_face_labeling_model("the model's kNN data has a non-finite value (training face " +
                                        std::to_string(i / columns) + ", feature " + std::to_string(i % columns) +
                                        ")");
  }
  labels.resize(count);
  for (std::size_t& l : labels) l = static_cast<std::size_t>(get_u64(payload, at));
}

} // namespace internal

/// \ingroup PkgTopologicalSignatures3Segmentation
/// Writes `model` in the format `read_face_labeling_model()` reads (open
/// `out` in binary mode: the payload is bytes).  Throws `std::runtime_error`
/// when the stream fails.
inline void write_face_labeling_model(std::ostream& out, const Face_labeling_model& m)
{
  const Face_feature_options& f = m.features;
  std::vector<std::string> radii;
  for (double r : f.signature_radii) radii.push_back(signature_radius_text(r));
  out << internal::face_labeling_model_magic << internal::face_labeling_model_version << '\n'
      << "classifier " << face_classifier_name(m.classifier) << '\n'
      << "labels " << m.label_count << '\n'
      << "with_signature " << (f.with_signature ? 1 : 0) << '\n'
      << "with_classical " << (f.with_classical ? 1 : 0) << '\n'
      << "with_hks " << (f.with_hks ? 1 : 0) << '\n'
      << "signature_dim " << f.signature_dimension << '\n'
      << "signature_values " << (!f.with_signature ? "none" : f.signature_quantiles ? "quantiles" : "raw") << '\n'
      << "signature_radii " << internal::joined(radii) << '\n'
      << "feature_definitions " << face_feature_definitions(f) << '\n'
      << "features " << m.feature_names.size() << ' ' << internal::joined(m.feature_names) << '\n';
  const std::streamsize precision = out.precision(17);
  out << "smoothness " << m.smoothness << '\n'
      << "neighbours " << m.neighbours << '\n'
      << "knn_metric " << (m.knn_metric == Knn_metric::chebyshev ? "chebyshev" : "euclidean") << '\n'
      << "checksum " << internal::fnv1a_hex(m.payload) << '\n'
      << "payload " << m.payload.size() << '\n';
  out.precision(precision);
  out.write(m.payload.data(), static_cast<std::streamsize>(m.payload.size()));
  if (!out) throw std::runtime_error("cannot write the labeling model");
}

/// \ingroup PkgTopologicalSignatures3Segmentation
/// Reads a model written by `write_face_labeling_model()` (any of the six
/// versions of the format; open `in` in binary mode) and checks it whole
/// before anything is computed with it: every field, the payload's size and
/// checksum, an XGBoost payload as XGBoost would read it (well-formed UBJSON,
/// a `multi:softprob` tree model of the file's feature and label counts whose
/// trees are trees; XGBoost trusts these and can crash or hang on corrupt
/// bytes), a kNN payload's rows and labels, and that its feature names are
/// those this version computes for its options.
/// \throws Invalid_face_labeling_model saying what is wrong.
inline Face_labeling_model read_face_labeling_model(std::istream& in)
{
  typedef Invalid_face_labeling_model Bad;
  std::string line;
  int version = 0;
  if (std::getline(in, line) && line.compare(0, 23, internal::face_labeling_model_magic) == 0 && line.size() == 24 &&
      line[23] >= '1' && line[23] <= '0' + internal::face_labeling_model_version)
    version = line[23] - '0';
  if (version == 0) throw Bad("not a toposig labeling model (written by toposig train)");
  Face_labeling_model m;
  auto field = [&](const std::string& name) {
    if (!std::getline(in, line) || line.compare(0, name.size() + 1, name + " ") != 0)
      throw Bad("malformed model file (expected the field \"" + name + "\")");
    return line.substr(name.size() + 1);
  };
  auto number = [&](const std::string& name, long long low, long long high) {
    const std::string text = field(name);
    std::istringstream is(text);
    long long x = 0;
    std::string rest;
    if (!(is >> x) || (is >> rest) || x < low || x > high)
      throw Bad("malformed model file (field \"" + name + "\" is \"" + text + "\")");
    return x;
  };
  const std::string classifier = field("classifier");
  try {
    m.classifier = face_classifier_from_name(classifier);
  } catch (const std::invalid_argument&) {
    throw Bad("unknown classifier \"" + classifier + "\" in the model");
  }
  Face_feature_options& f = m.features;
  m.label_count = static_cast<std::size_t>(number("labels", 1, max_face_label_count));
  f.with_signature = number("with_signature", 0, 1) == 1;
  f.with_classical = number("with_classical", 0, 1) == 1;
  f.with_hks = version >= 2 && number("with_hks", 0, 1) == 1;
  f.signature_dimension = static_cast<std::size_t>(number("signature_dim", 0, 1000));
  f.signature_quantiles = false; // before version 4, raw values
  if (version >= 4) {
    const std::string values = field("signature_values");
    if (values != "quantiles" && values != "raw" && !(values == "none" && !f.with_signature))
      throw Bad("malformed model file (signature_values \"" + values + "\", not quantiles or raw" +
                (f.with_signature ? ")" : " or none)"));
    f.signature_quantiles = values == "quantiles";
  }
  if (version >= 5) { // before, the global signature alone
    try {
      f.signature_radii = parse_signature_radii(field("signature_radii"), "malformed model file, signature_radii");
    } catch (const std::invalid_argument& e) {
      throw Bad(e.what());
    }
  }
  if (version >= 6) { // before, unrecorded: read as the features of this version
    const std::string theirs = field("feature_definitions"), ours = face_feature_definitions(f);
    if (theirs != ours)
      throw Bad("a model of features defined otherwise (" + theirs + ") than this toposig computes (" + ours +
                "): train it again");
  }
  {
    std::istringstream is(field("features"));
    std::size_t count = 0;
    std::string list;
    is >> count >> list;
    std::istringstream names(list);
    for (std::string name; std::getline(names, name, ',');) m.feature_names.push_back(name);
    if (m.feature_names.size() != count || count == 0)
      throw Bad("malformed model file (the feature list does not have its count)");
  }
  {
    std::istringstream is(field("smoothness"));
    std::string rest;
    if (!(is >> m.smoothness) || (is >> rest) || !(m.smoothness >= 0) || !std::isfinite(m.smoothness))
      throw Bad("malformed model file (smoothness)");
  }
  m.neighbours = static_cast<std::size_t>(number("neighbours", 1, 1 << 20));
  m.knn_metric = Knn_metric::euclidean; // the only one of version 1
  if (version >= 2) {
    const std::string metric = field("knn_metric");
    if (metric != "chebyshev" && metric != "euclidean") throw Bad("unknown kNN metric \"" + metric + "\" in the model");
    m.knn_metric = metric == "chebyshev" ? Knn_metric::chebyshev : Knn_metric::euclidean;
  }
  const bool with_checksum = version >= 3;
  const std::string checksum = with_checksum ? field("checksum") : "";
  const std::size_t size = static_cast<std::size_t>(number("payload", 0, 1ll << 40));
  // The bytes left, without reading them: a huge announced size is refused before any allocation.
  const std::streampos here = in.tellg();
  in.seekg(0, std::ios::end);
  const std::streampos end = in.tellg();
  in.seekg(here);
  const unsigned long long rest =
      here < 0 || end < here ? 0ull : static_cast<unsigned long long>(static_cast<std::streamoff>(end - here));
  if (size != rest)
    throw Bad("model file truncated or with trailing bytes (payload of " + std::to_string(size) + " bytes expected, " +
              std::to_string(rest) + " found)");
  m.payload.resize(size);
  if (!in.read(&m.payload[0], static_cast<std::streamsize>(size)) || in.peek() != std::char_traits<char>::eof())
    throw Bad("model file truncated or with trailing bytes (payload of " + std::to_string(size) + " bytes expected)");
  if (with_checksum && checksum != internal::fnv1a_hex(m.payload))
    throw Bad("corrupt model file (its payload does not match its checksum)");
  if (m.classifier != Face_classifier::nearest_neighbours) {
    // Even with a checksum: the one place where outside bytes reach XGBoost's loader.
    const std::string problem = internal::xgboost_model_problem(m.payload, m.feature_names.size(), m.label_count);
    if (!problem.empty()) throw Bad("corrupt model file (its XGBoost payload " + problem + ")");
  } else {
    try {
      internal::unpack_knn_payload(m.payload, m.feature_names.size(), m.knn_rows, m.knn_labels);
    } catch (const Bad& e) {
      throw Bad(std::string("corrupt model file (") + e.what() + ")");
    }
    for (std::size_t l : m.knn_labels)
      if (l >= m.label_count)
        throw Bad("corrupt model file (a kNN training label, " + std::to_string(l) + ", is not below the label count " +
                  std::to_string(m.label_count) + ")");
  }
  if (face_feature_names(f) != m.feature_names)
    throw Bad("the model was trained on other features than this toposig computes (train it again with this version)");
  return m;
}

} // namespace Topological_signatures_3
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIGNATURES_3_SEGMENTATION_FACE_LABELING_MODEL_H
