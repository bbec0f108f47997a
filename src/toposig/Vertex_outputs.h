// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef TOPOSIG_VERTEX_OUTPUTS_H
#define TOPOSIG_VERTEX_OUTPUTS_H

// The outputs of `signatures` and `diagrams`, written by those commands and by
// `merge` from a checkpoint, byte for byte the same.

#include "Base_vertex_job.h"
#include "Output_file.h"

#include <string>
#include <vector>

namespace toposig {

/// --format, or from the extension of -o: .npy, .ply, else csv.
std::string signature_format(const std::string& format_option, const std::string& output);

/// Checks the format and the colour component before any computation.
void check_signature_output(const std::string& format, bool color_by_given, long long color_by, long long dim,
                            const std::string& output);

/// Writes the signatures of the base vertices (indexed by vertex) and commits `output`.
void write_signatures(const Base_vertex_job& job, const std::vector<std::vector<double> >& signatures,
                      const std::string& format, std::size_t dim, std::size_t color_by, Output_file& output);

/// A diagram as a chunk's row: birth, death, birth, death, ...; and back.
std::vector<double> row_of_diagram(const CGAL::Topological_signatures_3::Persistence_diagram& d);
CGAL::Topological_signatures_3::Persistence_diagram diagram_of_row(const std::vector<double>& row);

/// Writes the diagrams of the base vertices (indexed by vertex): one NPY per
/// base vertex with `npy`, and the text into `output` when given (committed).
void write_diagrams(const Base_vertex_job& job,
                    const std::vector<CGAL::Topological_signatures_3::Persistence_diagram>& diagrams, bool npy,
                    const std::string& npy_prefix, Output_file* output);

} // namespace toposig

#endif // TOPOSIG_VERTEX_OUTPUTS_H
