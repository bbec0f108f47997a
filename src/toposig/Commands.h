// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef TOPOSIG_COMMANDS_H
#define TOPOSIG_COMMANDS_H

#include <CLI/CLI.hpp>

#include <functional>

namespace toposig {

/// A command of the tool: its options, declared on the subcommand `app`, and
/// `run`, called once the command line is parsed, which returns the exit status
/// (or throws: see main.cpp for the statuses of the errors).
struct Command
{
  CLI::App* app;
  std::function<int()> run;
};

// Each declares its command on `toposig`.
Command add_info_command(CLI::App& toposig);
Command add_signatures_command(CLI::App& toposig);
Command add_diagrams_command(CLI::App& toposig);
Command add_bottleneck_command(CLI::App& toposig);
Command add_stability_command(CLI::App& toposig);
Command add_plot_diagram_command(CLI::App& toposig);
Command add_render_command(CLI::App& toposig); // refuses to run when built without cairo
Command add_features_command(CLI::App& toposig);
Command add_train_command(CLI::App& toposig);
Command add_label_command(CLI::App& toposig);
Command add_evaluate_command(CLI::App& toposig);
Command add_match_command(CLI::App& toposig);
Command add_evaluate_map_command(CLI::App& toposig);
Command add_learn_weights_command(CLI::App& toposig);
Command add_view_command(CLI::App& toposig); // refuses to run when built without three.js
Command add_merge_command(CLI::App& toposig);

} // namespace toposig

#endif // TOPOSIG_COMMANDS_H
