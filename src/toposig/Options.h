// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef TOPOSIG_OPTIONS_H
#define TOPOSIG_OPTIONS_H

// The commands declare their options with CLI11, each once: its name, type,
// range, default, exclusions and help; the help text and the checks come from
// that declaration.  These are the kinds of options the commands share, with
// the tool's messages.

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace toposig {

/// The value must be a whole number in [low, high].
CLI::Validator whole_number_in(long long low, long long high);

/// The value must be a finite number >= 0.
CLI::Validator finite_non_negative();

/// The value must be one of `allowed`.
CLI::Validator one_of(const std::vector<std::string>& allowed);

/// An option with a text value, which may not be empty: an empty path would be
/// read as "standard output" or "none" by the options that default to them.
template <typename T>
CLI::Option* add_value(CLI::App* app, const std::string& name, T& value, const std::string& help)
{
  CLI::Option* option = app->add_option(name, value, help);
  option->check(CLI::Validator(
      [](std::string& text) { return text.empty() ? std::string("must not be empty") : std::string(); },
      ""));
  return option;
}

/// A whole-number option in [low, high], shown with its default.
template <typename T>
CLI::Option* add_integer(CLI::App* app, const std::string& name, T& value, long long low, long long high,
                         const std::string& help)
{
  // A transform, not a check: the validator hands CLI11 the decimal value it read.
  return add_value(app, name, value, help)->transform(whole_number_in(low, high))->capture_default_str();
}

/// A finite number >= 0, shown with its default unless `show_default` is false.
CLI::Option* add_non_negative(CLI::App* app, const std::string& name, double& value, const std::string& help,
                              bool show_default = true);

/// `--distance B`, one of `allowed` (default: dijkstra).
CLI::Option* add_distance(CLI::App* app, std::string& value, const std::vector<std::string>& allowed,
                          const std::string& help);

/// `--threads N`: 0 (all cores, the default) to 1024.
CLI::Option* add_threads(CLI::App* app, long long& value);

/// Whether `path` ends in `extension` (".npy"), in any case, as the mesh readers take extensions.
bool has_extension(const std::string& path, const std::string& extension);

/// `path`, the value of -o of a command whose output is a picture: it must
/// name a file ending in `extension` (".svg", in any case), never standard output.
std::string picture_output_path(const std::string& path, const std::string& extension);

/// The optional mesh argument of the commands that default to the mesh carried
/// with the package: `path()` gives the one given, or the carried one.
class Mesh_argument
{
  std::vector<std::string> m_paths;

public:
  void add_to(CLI::App* app);
  std::string path() const;
};

/// Gives `app` the tool's help layout.
void set_help_layout(CLI::App& app);

/// A subcommand of `toposig` with the tool's help layout: `description` in the
/// list of commands and atop its help, `details` below its options.
CLI::App* add_command(CLI::App& toposig, const std::string& name, const std::string& description,
                      const std::string& details = "");

/// A positional argument that must be given.
template <typename T>
CLI::Option* add_argument(CLI::App* app, const std::string& name, T& value, const std::string& help)
{
  return app->add_option(name, value, help)->required()->type_name("");
}

} // namespace toposig

#endif // TOPOSIG_OPTIONS_H
