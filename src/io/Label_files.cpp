// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#include "Label_files.h"

#include "Output_file.h"
#include "Text_input.h"

#include <fstream>
#include <stdexcept>

namespace toposig {

namespace TS = CGAL::Topological_signatures_3;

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

void write_model(const std::string& path, const TS::Face_labeling_model& model)
{
  Output_file out(path);
  try {
    TS::write_face_labeling_model(out.stream(), model);
  } catch (const std::runtime_error&) {
    throw std::runtime_error("cannot write the model file " + path);
  }
  out.commit();
}

TS::Face_labeling_model read_model(const std::string& path)
{
  std::ifstream in = open_input_file(path, "model", true);
  try {
    return TS::read_face_labeling_model(in);
  } catch (const TS::Invalid_face_labeling_model& e) {
    throw Usage_error(path + ": " + e.what());
  }
}

} // namespace toposig
