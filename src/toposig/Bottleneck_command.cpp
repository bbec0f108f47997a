// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

// `toposig bottleneck`: the exact bottleneck distance of two diagram files.

#include "Commands.h"
#include "Diagram_io.h"
#include "Options.h"

#include <CGAL/Topological_signatures_3/bottleneck_distance.h>

#include <array>
#include <iostream>
#include <memory>

namespace toposig {

Command add_bottleneck_command(CLI::App& toposig)
{
  CLI::App* app = add_command(toposig, "bottleneck", "the exact bottleneck distance between two diagram files",
"Prints the distance with 17 significant digits: essential points matched by sorted births (+inf "
              "when their numbers differ), finite points matched in l-infinity or to the diagonal.  A and B: lines "
              "`birth death` (`inf` allowed, `#` comments), or the output of `toposig diagrams` for one base "
              "vertex (lines `vertex birth death`).");
  auto files = std::make_shared<std::array<std::string, 2> >();
  add_argument(app, "A", (*files)[0], "the first diagram file");
  add_argument(app, "B", (*files)[1], "the second diagram file");
  return {app, [files] {
            const auto a = read_diagram((*files)[0]);
            const auto b = read_diagram((*files)[1]);
            std::cout << format_number(CGAL::Topological_signatures_3::bottleneck_distance(a, b)) << '\n';
            return 0;
          }};
}

} // namespace toposig
