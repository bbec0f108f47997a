// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef TOPOSIG_COMMANDS_H
#define TOPOSIG_COMMANDS_H

#include <string>
#include <vector>

namespace toposig {

// Each subcommand takes the arguments after its name and returns the exit code.
int run_info(const std::vector<std::string>& args);
int run_signatures(const std::vector<std::string>& args);
int run_diagrams(const std::vector<std::string>& args);
int run_bottleneck(const std::vector<std::string>& args);
int run_stability(const std::vector<std::string>& args);
int run_plot_diagram(const std::vector<std::string>& args);
int run_render(const std::vector<std::string>& args); // an error when built without cairo
int run_features(const std::vector<std::string>& args);
int run_train(const std::vector<std::string>& args);
int run_label(const std::vector<std::string>& args);
int run_evaluate(const std::vector<std::string>& args);
int run_match(const std::vector<std::string>& args);
int run_evaluate_map(const std::vector<std::string>& args);
int run_learn_weights(const std::vector<std::string>& args);

} // namespace toposig

#endif // TOPOSIG_COMMANDS_H
