// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef TOPOSIG_LABEL_FILES_H
#define TOPOSIG_LABEL_FILES_H

// The files of supervised labeling: per-face label and segmentation files
// (one whole number per line, as the Princeton benchmark's .lab and .seg) and
// the model files of `toposig train`.

#include <CGAL/Topological_signatures_3/Segmentation/Face_labeling_model.h>

#include <cstddef>
#include <string>
#include <vector>

namespace toposig {

/// One whole number from 0 to `largest` per line (blank lines and `#` comments
/// skipped); throws `Usage_error` unless there are exactly `expected` of them.
std::vector<std::size_t> read_face_labels(const std::string& path, std::size_t expected, long long largest = 1 << 20);
/// The same for a segmentation (`.seg`: a segment id per face), with messages that say so.
std::vector<std::size_t> read_face_segments(const std::string& path, std::size_t expected);

/// The model written whole or not at all; throws `Usage_error` when it cannot be.
void write_model(const std::string& path, const CGAL::Topological_signatures_3::Face_labeling_model& model);
/// Throws `Usage_error` naming the file and the problem.
CGAL::Topological_signatures_3::Face_labeling_model read_model(const std::string& path);

} // namespace toposig

#endif // TOPOSIG_LABEL_FILES_H
