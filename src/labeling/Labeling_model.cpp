// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#include "Labeling_model.h"

#include "Text_input.h"
#include "Feature_versions.h"
#include "Fnv1a.h"
#include "Output_file.h"
#include "Signature_radii.h"
#include "Xgboost_model_check.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>

namespace toposig {

namespace {

// Version 6 adds the definitions of the features (the versions the cache keys
// them by), so that a model is not applied to features computed otherwise;
// version 5 the signature radii (global, local); version 4 the signature
// values (area quantiles or raw); version 3 the payload's checksum (a corrupt
// XGBoost model can crash or hang XGBoost's loader); version 2 the heat kernel
// signature flag and the kNN metric.  Files of versions 1 (no HKS, Euclidean
// kNN), 2 (no checksum) and 3 are still read, all three with raw signature
// values; they and those of version 4 hold the global signature alone.
const char* const magic = "toposig-labeling-model 6";
const char* const magic_version_5 = "toposig-labeling-model 5";
const char* const magic_version_4 = "toposig-labeling-model 4";
const char* const magic_version_3 = "toposig-labeling-model 3";
const char* const magic_version_2 = "toposig-labeling-model 2";
const char* const magic_version_1 = "toposig-labeling-model 1";

std::string hex(std::uint64_t x)
{
  static const char digits[] = "0123456789abcdef";
  std::string s(16, '0');
  for (int i = 15; i >= 0; --i, x >>= 4) s[i] = digits[x & 15];
  return s;
}

void put_u64(std::string& out, std::uint64_t x)
{
  for (int i = 0; i < 8; ++i) out.push_back(static_cast<char>((x >> (8 * i)) & 0xFF));
}

std::uint64_t get_u64(const std::string& in, std::size_t& at)
{
  if (at + 8 > in.size()) throw Usage_error("the model's kNN data is truncated");
  std::uint64_t x = 0;
  for (int i = 7; i >= 0; --i) x = (x << 8) | static_cast<unsigned char>(in[at + i]);
  at += 8;
  return x;
}

std::string join(const std::vector<std::string>& names)
{
  std::string s;
  for (const std::string& n : names) s += (s.empty() ? "" : ",") + n;
  return s;
}

std::vector<std::string> radius_texts(const std::vector<double>& radii)
{
  std::vector<std::string> texts;
  for (double r : radii) texts.push_back(signature_radius_text(r));
  return texts;
}

} // namespace

void write_model(const std::string& path, const Labeling_model& m)
{
  Output_file out(path);
  std::ostream& s = out.stream();
  s << magic << '\n'
    << "classifier " << m.classifier << '\n'
    << "labels " << m.label_count << '\n'
    << "with_signature " << (m.features.with_signature ? 1 : 0) << '\n'
    << "with_classical " << (m.features.with_classical ? 1 : 0) << '\n'
    << "with_hks " << (m.features.with_hks ? 1 : 0) << '\n'
    << "signature_dim " << m.features.signature_dim << '\n'
    << "signature_values "
    << (!m.features.with_signature ? "none" : m.features.signature_quantiles ? "quantiles" : "raw") << '\n'
    << "signature_radii " << join(radius_texts(m.features.signature_radii)) << '\n'
    << "feature_definitions " << feature_definitions(m.features) << '\n'
    << "features " << m.feature_names.size() << ' ' << join(m.feature_names) << '\n';
  s.precision(17);
  s << "smoothness " << m.smoothness << '\n'
    << "neighbours " << m.neighbours << '\n'
    << "knn_metric " << m.knn_metric << '\n'
    << "checksum " << hex(fnv1a(m.payload)) << '\n'
    << "payload " << m.payload.size() << '\n';
  s.write(m.payload.data(), static_cast<std::streamsize>(m.payload.size()));
  if (!s) throw std::runtime_error("cannot write the model file " + path);
  out.commit();
}

Labeling_model read_model(const std::string& path)
{
  std::ifstream in = open_input_file(path, "model", true);
  std::string line;
  if (!std::getline(in, line) ||
      (line != magic && line != magic_version_5 && line != magic_version_4 && line != magic_version_3 &&
       line != magic_version_2 && line != magic_version_1))
    throw Usage_error(path + ": not a toposig labeling model (written by toposig train)");
  const bool version_1 = line == magic_version_1, version_6 = line == magic;
  const bool version_5 = version_6 || line == magic_version_5; // version 5 or later
  const bool version_4 = version_5 || line == magic_version_4;
  const bool with_checksum = version_4 || line == magic_version_3;
  Labeling_model m;
  auto field = [&](const std::string& name) {
    if (!std::getline(in, line) || line.compare(0, name.size() + 1, name + " ") != 0)
      throw Usage_error(path + ": malformed model file (expected the field \"" + name + "\")");
    return line.substr(name.size() + 1);
  };
  auto number = [&](const std::string& name, long long low, long long high) {
    const std::string text = field(name);
    std::istringstream is(text);
    long long x = 0;
    std::string rest;
    if (!(is >> x) || (is >> rest) || x < low || x > high)
      throw Usage_error(path + ": malformed model file (field \"" + name + "\" is \"" + text + "\")");
    return x;
  };
  m.classifier = field("classifier");
  if (!known_classifier(m.classifier))
    throw Usage_error(path + ": unknown classifier \"" + m.classifier + "\" in the model");
  m.label_count = static_cast<std::size_t>(number("labels", 1, max_label_count));
  m.features.with_signature = number("with_signature", 0, 1) == 1;
  m.features.with_classical = number("with_classical", 0, 1) == 1;
  m.features.with_hks = !version_1 && number("with_hks", 0, 1) == 1;
  m.features.signature_dim = static_cast<std::size_t>(number("signature_dim", 0, 1000));
  m.features.signature_quantiles = false;
  if (version_4) {
    const std::string values = field("signature_values");
    if (values != "quantiles" && values != "raw" && !(values == "none" && !m.features.with_signature))
      throw Usage_error(path + ": malformed model file (signature_values \"" + values + "\", not quantiles or raw" +
                        (m.features.with_signature ? ")" : " or none)"));
    m.features.signature_quantiles = values == "quantiles";
  }
  if (version_5) // before, the global signature alone
    m.features.signature_radii = parse_signature_radii(field("signature_radii"), path + ": malformed model file, signature_radii");
  if (version_6) { // before, unrecorded: read as the features of the toposig that reads the file
    const std::string theirs = field("feature_definitions"), ours = feature_definitions(m.features);
    if (theirs != ours)
      throw Usage_error(path + ": a model of features defined otherwise (" + theirs + ") than this toposig computes (" +
                        ours + "): train it again");
  }
  {
    std::istringstream is(field("features"));
    std::size_t count = 0;
    std::string list;
    is >> count >> list;
    std::istringstream names(list);
    for (std::string name; std::getline(names, name, ',');) m.feature_names.push_back(name);
    if (m.feature_names.size() != count || count == 0)
      throw Usage_error(path + ": malformed model file (the feature list does not have its count)");
  }
  {
    std::istringstream is(field("smoothness"));
    std::string rest;
    if (!(is >> m.smoothness) || (is >> rest) || !(m.smoothness >= 0) || !std::isfinite(m.smoothness))
      throw Usage_error(path + ": malformed model file (smoothness)");
  }
  m.neighbours = static_cast<std::size_t>(number("neighbours", 1, 1 << 20));
  if (!version_1) {
    m.knn_metric = field("knn_metric");
    if (m.knn_metric != "chebyshev" && m.knn_metric != "euclidean")
      throw Usage_error(path + ": unknown kNN metric \"" + m.knn_metric + "\" in the model");
  }
  const std::string checksum = with_checksum ? field("checksum") : "";
  const std::size_t size = static_cast<std::size_t>(number("payload", 0, 1ll << 40));
  const unsigned long long rest = bytes_left(in);
  if (size != rest)
    throw Usage_error(path + ": model file truncated or with trailing bytes (payload of " + std::to_string(size) +
                      " bytes expected, " + std::to_string(rest) + " found)");
  m.payload.resize(size);
  if (!in.read(&m.payload[0], static_cast<std::streamsize>(size)) || in.peek() != std::char_traits<char>::eof())
    throw Usage_error(path + ": model file truncated or with trailing bytes (payload of " + std::to_string(size) +
                      " bytes expected)");
  if (with_checksum && checksum != hex(fnv1a(m.payload)))
    throw Usage_error(path + ": corrupt model file (its payload does not match its checksum)");
  // Even with a checksum: the one place where outside bytes reach XGBoost's loader.
  if (m.classifier != "knn") // boosted trees or a forest: an XGBoost model either way
    if (const std::string problem = xgboost_model_problem(m.payload, m.feature_names.size(), m.label_count);
        !problem.empty())
      throw Usage_error(path + ": corrupt model file (its XGBoost payload " + problem + ")");
  if (m.classifier == "knn") { // unpacked and checked here, before any feature is computed
    try {
      unpack_knn_payload(m.payload, m.feature_names.size(), m.knn_rows, m.knn_labels);
    } catch (const Usage_error& e) {
      throw Usage_error(path + ": corrupt model file (" + e.what() + ")");
    }
    for (std::size_t l : m.knn_labels)
      if (l >= m.label_count)
        throw Usage_error(path + ": corrupt model file (a kNN training label, " + std::to_string(l) +
                          ", is not below the label count " + std::to_string(m.label_count) + ")");
  }
  return m;
}

std::string pack_knn_payload(const std::vector<double>& rows, std::size_t columns, const std::vector<std::size_t>& labels)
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

void unpack_knn_payload(const std::string& payload, std::size_t columns, std::vector<double>& rows,
                        std::vector<std::size_t>& labels)
{
  std::size_t at = 0;
  const std::uint64_t count = get_u64(payload, at), c = get_u64(payload, at);
  if (c != columns) throw Usage_error("the model's kNN data has " + std::to_string(c) + " columns, its features " +
                                      std::to_string(columns));
  if (count == 0) throw Usage_error("the model's kNN data has no training face");
  if (count > payload.size() / 8 / (columns + 1) || payload.size() != 16 + 8 * count * (columns + 1))
    throw Usage_error("the model's kNN data has a bad size");
  rows.resize(count * columns);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const std::uint64_t bits = get_u64(payload, at);
    std::memcpy(&rows[i], &bits, 8);
    // Files of version 2 have no checksum: a NaN would silently never be a neighbour.
    if (!std::isfinite(rows[i]))
      throw Usage_error("the model's kNN data has a non-finite value (training face " + std::to_string(i / columns) +
                        ", feature " + std::to_string(i % columns) + ")");
  }
  labels.resize(count);
  for (std::size_t& l : labels) l = static_cast<std::size_t>(get_u64(payload, at));
}

namespace {

// One whole number per face; `kind` names the file, `one` and `many` its numbers.
std::vector<std::size_t> read_per_face(const std::string& path, std::size_t expected, long long largest,
                                       const std::string& kind, const std::string& one, const std::string& many)
{
  const std::vector<long long> values = read_numbers_per_line(path, kind, one, 0, largest);
  if (values.size() != expected)
    throw Usage_error(path + ": " + counted(values.size(), one, many) + " for a mesh of " +
                      counted(expected, "face", "faces") + " (one " + one + " per face, in the file's face order)");
  return std::vector<std::size_t>(values.begin(), values.end());
}

} // namespace

std::vector<std::size_t> read_face_labels(const std::string& path, std::size_t expected, long long largest)
{
  return read_per_face(path, expected, largest, "label", "label", "labels");
}

std::vector<std::size_t> read_face_segments(const std::string& path, std::size_t expected)
{
  return read_per_face(path, expected, 1 << 20, "segmentation", "segment id", "segment ids");
}

void write_face_labels(const std::string& path, const std::vector<std::size_t>& labels)
{
  Output_file out(path);
  for (std::size_t l : labels) out.stream() << l << '\n';
  out.commit();
}

} // namespace toposig
