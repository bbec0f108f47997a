// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#include "Options.h"
#include "Mesh_io.h"
#include "Text_input.h"

#include <cctype>
#include <cmath>
#include <limits>
#include <cstdlib>
#include <memory>
#include <sstream>

namespace toposig {

CLI::Validator whole_number_in(long long low, long long high)
{
  const std::string range = std::to_string(low) + " and " + std::to_string(high);
  return CLI::Validator(
      [low, high, range](std::string& text) -> std::string {
        std::size_t used = 0;
        long long value = 0;
        try {
          value = std::stoll(text, &used);
        } catch (const std::out_of_range&) {
          return "must be between " + range + ", not " + toposig::quoted(text);
        } catch (const std::exception&) {
          used = 0;
        }
        if (used == 0 || used != text.size()) return "must be a whole number, not " + toposig::quoted(text);
        if (value < low || value > high) return "must be between " + range + ", not " + toposig::quoted(text);
        text = std::to_string(value); // CLI11 reads a leading 0 as octal: "010" is ten here
        return std::string();
      },
      high == std::numeric_limits<long long>::max() ? "at least " + std::to_string(low)
                                                    : "from " + std::to_string(low) + " to " + std::to_string(high));
}

CLI::Validator finite_non_negative()
{
  return CLI::Validator(
      [](std::string& text) -> std::string {
        char* end = nullptr;
        const double x = std::strtod(text.c_str(), &end);
        if (text.empty() || *end != '\0' || !std::isfinite(x) || x < 0)
          return "must be a finite number >= 0, not " + toposig::quoted(text);
        return std::string();
      },
      ">= 0");
}

CLI::Validator one_of(const std::vector<std::string>& allowed)
{
  std::string list;
  for (std::size_t i = 0; i < allowed.size(); ++i)
    list += (i == 0 ? "" : i + 1 == allowed.size() ? " or " : ", ") + allowed[i];
  return CLI::Validator(
      [allowed, list](std::string& text) -> std::string {
        for (const std::string& a : allowed)
          if (text == a) return std::string();
        return "must be " + list + ", not " + toposig::quoted(text);
      },
      "");
}

CLI::Option* add_non_negative(CLI::App* app, const std::string& name, double& value, const std::string& help,
                              bool show_default)
{
  CLI::Option* option = add_value(app, name, value, help)->check(finite_non_negative());
  return show_default ? option->capture_default_str() : option;
}

CLI::Option* add_distance(CLI::App* app, std::string& value, const std::vector<std::string>& allowed,
                          const std::string& help)
{
  return add_value(app, "--distance", value, help)->check(one_of(allowed))->capture_default_str()->type_name("B");
}

CLI::Option* add_threads(CLI::App* app, long long& value)
{
  return add_integer(app, "--threads", value, 0, 1024, "number of threads (0: all cores); the output does not "
                                                        "depend on it")
      ->type_name("N");
}

bool has_extension(const std::string& path, const std::string& extension)
{
  if (path.size() < extension.size()) return false;
  for (std::size_t i = 0; i < extension.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(path[path.size() - extension.size() + i])) != extension[i])
      return false;
  return true;
}

std::string picture_output_path(const std::string& path, const std::string& extension)
{
  if (path.empty() || path == "-")
    throw Usage_error("-o FILE" + extension + " is needed: the picture goes to a file");
  if (path.size() <= extension.size() || !has_extension(path, extension))
    throw Usage_error("-o " + path + ": the output must be a " + extension + " file");
  return path;
}

void Mesh_argument::add_to(CLI::App* app)
{
  app->add_option("MESH", m_paths, "OFF, OBJ, PLY or STL file (default: the mesh carried with the package)")
      ->type_name("");
}

std::string Mesh_argument::path() const
{
  if (m_paths.size() > 1) throw Usage_error("more than one mesh given (see --help)");
  return m_paths.empty() ? default_mesh_path() : m_paths[0];
}

namespace {

// `text` cut into lines of at most `width` characters at spaces (a longer word
// stands alone), keeping its own line breaks.
std::string wrapped(const std::string& text, std::size_t width)
{
  std::string out, line;
  std::istringstream paragraphs(text);
  std::string paragraph;
  bool first_paragraph = true;
  while (std::getline(paragraphs, paragraph)) {
    if (!first_paragraph) out += '\n';
    first_paragraph = false;
    std::istringstream words(paragraph);
    std::string word;
    line.clear();
    while (words >> word) {
      if (!line.empty() && line.size() + 1 + word.size() > width) {
        out += line + '\n';
        line.clear();
      }
      line += (line.empty() ? "" : " ") + word;
    }
    out += line;
  }
  return out;
}

// The tool's help layout: "usage:" in lower case, as the tool's messages; an
// option's value named by its placeholder alone, and its default, range and
// exclusions said in words after its help; text wrapped to 100 columns.
class Help_formatter : public CLI::Formatter
{
  static constexpr std::size_t width = 100;

public:
  Help_formatter()
  {
    label("Usage", "usage");
    column_width(26);
  }

  std::string make_description(const CLI::App* app) const override
  {
    return wrapped(app->get_description(), width) + "\n";
  }

  std::string make_usage(const CLI::App* app, std::string name) const override
  {
    if (!app->get_parent()) return "usage: " + name + " COMMAND [ARGS]   (" + name + " COMMAND --help for each)\n";
    return CLI::Formatter::make_usage(app, name);
  }

  // CLI11 appends the descriptions of the validators to the type name, after colons.
  static std::string placeholder(const CLI::Option* option)
  {
    const std::string name = option->get_type_name();
    return name.substr(0, name.find(':'));
  }
  static std::vector<std::string> validator_descriptions(const CLI::Option* option)
  {
    std::vector<std::string> parts;
    std::istringstream name(option->get_type_name());
    std::string part;
    std::getline(name, part, ':');
    while (std::getline(name, part, ':'))
      if (!part.empty()) parts.push_back(part);
    return parts;
  }

  std::string make_option_opts(const CLI::Option* option) const override
  {
    if (option->get_type_size() == 0) return "";
    std::string opts = placeholder(option).empty() ? "" : " " + placeholder(option);
    if (option->get_expected_max() >= CLI::detail::expected_max_vector_size) opts += " ...";
    return opts;
  }

  std::string make_option_desc(const CLI::Option* option) const override
  {
    std::vector<std::string> notes = validator_descriptions(option);
    if (!option->get_default_str().empty()) notes.push_back("default " + option->get_default_str());
    if (option->get_required() && !option->get_positional()) notes.push_back("required");
    for (const CLI::Option* other : option->get_needs()) notes.push_back("with " + other->get_name());
    std::string excluded;
    for (const CLI::Option* other : option->get_excludes())
      excluded += (excluded.empty() ? "" : ", ") + other->get_name();
    if (!excluded.empty()) notes.push_back("not with " + excluded);
    std::string description = option->get_description();
    if (!notes.empty()) {
      description += " (";
      for (std::size_t i = 0; i < notes.size(); ++i) description += (i ? "; " : "") + notes[i];
      description += ")";
    }
    return wrapped(description, width - column_width_);
  }

  std::string make_subcommand(const CLI::App* command) const override
  {
    std::stringstream out;
    CLI::detail::format_help(out, command->get_name(), wrapped(command->get_description(), width - column_width_),
                             column_width_);
    return out.str();
  }

  std::string make_footer(const CLI::App* app) const override
  {
    return app->get_footer().empty() ? std::string() : wrapped(app->get_footer(), width) + "\n";
  }
};

} // namespace

void set_help_layout(CLI::App& app) { app.formatter(std::make_shared<Help_formatter>()); }

CLI::App* add_command(CLI::App& toposig, const std::string& name, const std::string& description,
                      const std::string& details)
{
  CLI::App* app = toposig.add_subcommand(name, description);
  app->footer(details);
  app->group("commands");
  set_help_layout(*app);
  // Unknown options are reported by the tool, in its own words (see main.cpp).
  app->allow_extras();
  return app;
}

} // namespace toposig
