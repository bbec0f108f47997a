// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

// `toposig plot-diagram`: the persistence diagram of one base vertex as an SVG
// picture, in the style of the paper's figures.

#include "Commands.h"
#include "Diagram_svg.h"
#include "Distance_backend_names.h"
#include "Mesh_io.h"
#include "Options.h"
#include "Text_input.h"
#include "Output_file.h"

#include <CGAL/Topological_signatures_3.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace toposig {

namespace TS = CGAL::Topological_signatures_3;

namespace {

struct Plot_options
{
  Mesh_argument mesh;
  std::string vertex, distance = "dijkstra", output;
  bool log = false;
};

int run_plot_diagram(const Plot_options& o)
{
  // The command line is checked before the mesh is read and the distances computed.
  const std::string output_path = picture_output_path(o.output, ".svg");
  const std::string& distance = o.distance;
  const bool use_log = o.log;

  const std::string path = o.mesh.path();
  const Mesh mesh = read_mesh(path);
  require_vertices_and_edges(mesh, path);
  const std::vector<std::size_t> index = parse_index_list(o.vertex, mesh.number_of_vertices(), "--vertex");
  if (index.size() != 1) throw Usage_error("--vertex takes one vertex index, not a list");
  const Mesh::Vertex_index v(static_cast<Mesh::size_type>(index[0]));

  const TS::Persistence_diagram diagram = with_distance_backend(distance, [&](auto backend) {
    return TS::vertex_persistence_diagram(mesh, v, TS::parameters::distance_backend(backend));
  });

  std::string name = path.substr(path.find_last_of('/') + 1);
  const std::string title = name + ", vertex " + std::to_string(index[0]) + " (" + distance + " distance" +
                            (use_log ? ", log(1 + t)" : "") + ")";
  Output_file output(output_path);
  write_diagram_svg(output.stream(), diagram, use_log, title);
  output.commit();
  return 0;
}

} // namespace

Command add_plot_diagram_command(CLI::App& toposig)
{
  CLI::App* app =
      add_command(toposig, "plot-diagram", "the persistence diagram of one base vertex as an SVG picture",
                  "Birth on x, death on y (same scale), the diagonal, the finite points coloured by their persistence "
                  "(death - birth), and the essential point on a dashed line \"+inf\" above the plot.");
  auto o = std::make_shared<Plot_options>();
  o->mesh.add_to(app);
  add_value(app, "--vertex", o->vertex, "the base vertex (0-based index in the file's vertex order)")
      ->type_name("I")
      ->required();
  add_distance(app, o->distance, {"dijkstra", "exact", "heat"}, "dijkstra, exact or heat");
  app->add_flag("--log", o->log, "plot log(1 + t), the scaling of the signatures, instead of t");
  add_value(app, "-o,--output", o->output, "the output picture")->type_name("FILE.svg");
  return {app, [o] { return run_plot_diagram(*o); }};
}

} // namespace toposig
