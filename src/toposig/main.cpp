// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

// toposig: stable topological signatures for points on 3D shapes, from the command line.

#include "Command_line.h"
#include "Commands.h"
#include "Output_file.h"

#include <exception>
#include <iostream>
#include <map>
#include <new>
#include <string>
#include <vector>

namespace {

const char* general_help =
    "usage: toposig COMMAND [ARGS]   (toposig COMMAND --help for each)\n"
    "\n"
    "Stable topological signatures for points on 3D shapes (Carriere, Oudot,\n"
    "Ovsjanikov, SGP 2015), on the CGAL package Topological_signatures_3.\n"
    "\n"
    "commands:\n"
    "  info         what a mesh is made of (components, boundary, genus, defects)\n"
    "  signatures   the vector signature of each base vertex (CSV, NPY or PLY)\n"
    "  diagrams     the persistence diagram of each base vertex\n"
    "  bottleneck   the exact bottleneck distance between two diagram files\n"
    "  stability    checks the stability theorems on a mesh and a perturbed copy\n"
    "  plot-diagram the persistence diagram of one base vertex as an SVG picture\n"
    "  render       the mesh coloured by a signature component, as a PNG picture\n"
    "  features     the per-face features of train and label, cached per mesh\n"
    "  train        trains a face labeler from meshes and their per-face labels\n"
    "  label        labels the faces of a mesh with a trained model (CRF-smoothed)\n"
    "  evaluate     accuracy and Rand index error of a face labeling\n"
    "  match        a point-to-point map between two meshes (functional maps with\n"
    "               the signature, HKS and WKS as probe functions, ZoomOut)\n"
    "  evaluate-map geodesic errors of a map against a ground truth (TOSCA .vts)\n"
    "  learn-weights the weights of match's probe functions, learned on pairs of\n"
    "               meshes with a known correspondence (TOSCA .vts)\n"
    "\n"
    "With no mesh argument, info, signatures, diagrams, plot-diagram, render and\n"
    "stability run on the mesh carried with the package.\n";

// What a command wrote to standard output must have reached it: a full disk
// or a closed pipe is an error, not a success (status 2, as for an output file
// that cannot be written).
int finish(int status, const std::string& who)
{
  std::cout.flush();
  if (std::cout) return status;
  std::cerr << who << ": cannot write to standard output\n";
  return status == 0 ? 2 : status;
}

} // namespace

int main(int argc, char** argv)
{
  // Ctrl-C leaves no temporary output file behind, and exits with status 130.
  toposig::install_interrupt_handler();
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty()) { // a usage error: the help goes with the other errors
    std::cerr << general_help;
    return 2;
  }
  if (args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    std::cout << general_help;
    return finish(0, "toposig");
  }
  const std::map<std::string, int (*)(const std::vector<std::string>&)> commands = {
      {"info", toposig::run_info},
      {"signatures", toposig::run_signatures},
      {"diagrams", toposig::run_diagrams},
      {"bottleneck", toposig::run_bottleneck},
      {"stability", toposig::run_stability},
      {"plot-diagram", toposig::run_plot_diagram},
      {"render", toposig::run_render},
      {"features", toposig::run_features},
      {"train", toposig::run_train},
      {"label", toposig::run_label},
      {"evaluate", toposig::run_evaluate},
      {"match", toposig::run_match},
      {"evaluate-map", toposig::run_evaluate_map},
      {"learn-weights", toposig::run_learn_weights},
  };
  auto command = commands.find(args[0]);
  if (command == commands.end()) {
    std::cerr << "toposig: unknown command \"" << args[0] << "\" (see toposig --help)\n";
    return 2;
  }
  const std::vector<std::string> rest(args.begin() + 1, args.end());
  try {
    return finish(command->second(rest), "toposig " + args[0]);
  } catch (const toposig::Usage_error& e) {
    std::cerr << "toposig " << args[0] << ": " << e.what() << '\n';
    return 2;
  } catch (const std::invalid_argument& e) {
    std::cerr << "toposig " << args[0] << ": invalid input: " << e.what() << '\n';
    return 1;
  } catch (const std::bad_alloc&) {
    std::cerr << "toposig " << args[0] << ": out of memory\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "toposig " << args[0] << ": error: " << e.what() << '\n';
    return 1;
  }
}
