// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef TOPOSIG_DIAGRAM_SVG_H
#define TOPOSIG_DIAGRAM_SVG_H

// A persistence diagram drawn as an SVG picture, in the style of the paper's
// figures (the picture of `toposig plot-diagram`).

#include <CGAL/Topological_signatures_3/Persistence_diagram.h>

#include <ostream>
#include <string>

namespace toposig {

/// Birth on x, death on y (both through log(1 + t) with `use_log`), the
/// diagonal, the points coloured by persistence (viridis), the essential points
/// on a dashed line above the others, axes with ticks, and `title`.
void write_diagram_svg(std::ostream& out, const CGAL::Topological_signatures_3::Persistence_diagram& diagram,
                       bool use_log, const std::string& title);

} // namespace toposig

#endif // TOPOSIG_DIAGRAM_SVG_H
