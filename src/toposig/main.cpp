// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

// toposig: stable topological signatures for points on 3D shapes, from the command line.

#include "Commands.h"
#include "Mpi_job.h"
#include "Options.h"
#include "Output_file.h"
#include "Text_input.h"

#include <CGAL/Topological_signatures_3/Segmentation/Invalid_face_labeling_model.h>

#include <chrono>
#include <cstdio>
#include <exception>
#include <iostream>
#include <new>
#include <string>
#include <thread>
#include <vector>

namespace {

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

// The arguments CLI11 left over: an option no declaration knows, or a
// positional argument too many.
void refuse_extra_arguments(const CLI::App& app)
{
  for (const std::string& extra : app.remaining()) {
    if (extra == "--") continue;
    if (extra.size() > 1 && extra[0] == '-')
      throw toposig::Usage_error("unknown option " + extra.substr(0, extra.find('=')) + " (see --help)");
    throw toposig::Usage_error("unexpected argument \"" + extra + "\" (see --help)");
  }
}

// The tool, once MPI (if any) is started.
int run_tool(int argc, char** argv)
{
  using namespace toposig;
  // Ctrl-C leaves no temporary output file behind, and exits with status 130.
  install_interrupt_handler();

  CLI::App toposig("Stable topological signatures for points on 3D shapes (Carriere, Oudot, Ovsjanikov, SGP "
                   "2015), on the CGAL package Topological_signatures_3.",
                   "toposig");
  set_help_layout(toposig);
  // One command per run: once it is parsed, a word named like another command
  // (a file called "label") is an argument, not a second command.
  toposig.require_subcommand(0, 1);
  toposig.footer("toposig COMMAND --help gives the options of each command.  With no mesh argument, info, "
                 "signatures, diagrams, plot-diagram, render, stability and view run on the mesh carried with the "
                 "package.");
  std::vector<Command> commands = {
      add_info_command(toposig),       add_signatures_command(toposig), add_diagrams_command(toposig),
      add_bottleneck_command(toposig), add_stability_command(toposig),  add_plot_diagram_command(toposig),
      add_render_command(toposig),     add_features_command(toposig),   add_train_command(toposig),
      add_label_command(toposig),      add_evaluate_command(toposig),   add_match_command(toposig),
      add_evaluate_map_command(toposig), add_learn_weights_command(toposig), add_view_command(toposig),
      add_merge_command(toposig)};
  const std::string first = argc > 1 ? argv[1] : "";
  if (argc < 2) { // a usage error: the help goes with the other errors
    std::cerr << toposig.help();
    return 2;
  }
  if (first == "--help" || first == "-h" || first == "help") {
    std::cout << toposig.help();
    return finish(0, "toposig");
  }
  const Command* chosen = nullptr;
  for (const Command& command : commands)
    if (command.app->get_name() == first) chosen = &command;
  if (!chosen) {
    std::cerr << "toposig: unknown command \"" << toposig::printable(first) << "\" (see toposig --help)\n";
    return 2;
  }
  const std::string who = "toposig " + first;
  const Mpi_job& mpi = Mpi_job::instance();
  if (mpi.size() > 1 && first != "signatures" && first != "diagrams") {
    if (mpi.rank() == 0)
      std::cerr << who << " does not run on several MPI ranks: only signatures and diagrams do\n";
    return 2;
  }
  try {
    toposig.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    std::cout << chosen->app->help("toposig");
    return finish(0, who);
  } catch (const CLI::ParseError& e) {
    std::string message = e.what();
    const std::size_t colon = message.find(": ");
    const std::string option = message.substr(0, colon);
    // CLI11 writes "--dim: must be ..." where the tool's messages read
    // "--dim must be ..." (the validators of Options.h are worded for that),
    // and its counts of values where the tool says what is wrong.
    if (dynamic_cast<const CLI::ValidationError*>(&e) && colon != std::string::npos) {
      message.erase(colon, 1);
    } else if (dynamic_cast<const CLI::ArgumentMismatch*>(&e) && colon != std::string::npos) {
      unsigned long expected = 0, received = 0;
      if (std::sscanf(message.c_str() + colon, ": At Most %lu required but received %lu", &expected, &received) == 2)
        message = expected == 1 ? "option " + option + " given more than once"
                                : "option " + option + " takes " + std::to_string(expected) + " values, not " +
                                      std::to_string(received);
      else if (std::sscanf(message.c_str() + colon, ": At least %lu required but received %lu", &expected,
                           &received) == 2)
        message =
            "option " + option + " needs " + std::to_string(expected) + " values, not " + std::to_string(received);
      else if (message.size() > 8 && message.compare(message.size() - 8, 8, " missing") == 0)
        message = "option " + option + " needs a value";
    }
    if (mpi.rank() == 0) std::cerr << who << ": " << printable(message) << '\n';
    return 2;
  }
  try {
    refuse_extra_arguments(*chosen->app);
    return finish(chosen->run(), who);
  } catch (const Usage_error& e) {
    // The same on every rank of an MPI job: said once.
    if (mpi.rank() == 0) std::cerr << who << ": " << e.what() << '\n';
    return 2;
  } catch (const CGAL::Topological_signatures_3::Invalid_face_labeling_model& e) {
    // A model file that XGBoost cannot load: a file that cannot be read as asked.
    std::cerr << who << ": " << e.what() << '\n';
    return 2;
  } catch (const std::invalid_argument& e) {
    std::cerr << who << ": invalid input: " << e.what() << '\n';
    return 1;
  } catch (const std::bad_alloc&) {
    std::cerr << who << ": out of memory\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << who << ": error: " << e.what() << '\n';
    return 1;
  }
}

} // namespace

int main(int argc, char** argv)
{
  toposig::Mpi_job& mpi = toposig::Mpi_job::instance();
  mpi.start(&argc, &argv);
  const int status = run_tool(argc, argv);
  // A rank that fails ends the whole job: the others may be waiting for it.
  // An error on every rank (a usage error) is said by rank 0 alone: the
  // others leave it a moment to say it before the job ends.
  if (status != 0 && mpi.size() > 1) {
    if (mpi.rank() != 0) std::this_thread::sleep_for(std::chrono::seconds(1));
    mpi.abort(status);
  }
  mpi.finish();
  return status;
}
