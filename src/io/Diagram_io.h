// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef TOPOSIG_DIAGRAM_IO_H
#define TOPOSIG_DIAGRAM_IO_H

#include <CGAL/Topological_signatures_3/Persistence_diagram.h>

#include <string>

namespace toposig {

/// Reads a persistence diagram from a text file: lines `birth death`, or lines
/// `vertex birth death` of one base vertex (the output of `toposig diagrams`);
/// `inf` for an infinite death; `#` starts a comment; blank lines are ignored.
/// Throws `Usage_error` naming the file, the line and the problem.
CGAL::Topological_signatures_3::Persistence_diagram read_diagram(const std::string& path);

/// `x` with 17 significant digits, `inf` for +infinity.
std::string format_number(double x);

} // namespace toposig

#endif // TOPOSIG_DIAGRAM_IO_H
