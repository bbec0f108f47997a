// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#include "Diagram_io.h"
#include "Text_input.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>
#include <vector>

namespace toposig {

namespace {

enum class Number { ok, not_a_number, too_large };

Number parse_number(const std::string& token, double& x)
{
  if (token == "inf" || token == "+inf" || token == "Inf" || token == "infinity") {
    x = std::numeric_limits<double>::infinity();
    return Number::ok;
  }
  // strtod reads hexadecimal floats too; diagrams are written in decimal.
  if (token.find_first_of("xX") != std::string::npos) return Number::not_a_number;
  errno = 0;
  char* end = nullptr;
  x = std::strtod(token.c_str(), &end);
  if (end == token.c_str() || *end != '\0') return Number::not_a_number;
  // An underflow (1e-400) is a number, read as 0 or a subnormal; an overflow is not.
  return errno == ERANGE && std::isinf(x) ? Number::too_large : Number::ok;
}

} // namespace

CGAL::Topological_signatures_3::Persistence_diagram read_diagram(const std::string& path)
{
  std::ifstream in = open_input_file(path, "diagram");
  CGAL::Topological_signatures_3::Persistence_diagram diagram;
  std::string line, base_vertex;
  std::size_t line_number = 0, columns = 0;
  while (std::getline(in, line)) {
    ++line_number;
    const std::size_t hash = line.find('#');
    if (hash != std::string::npos) line.erase(hash);
    std::istringstream tokens(line);
    std::vector<std::string> fields;
    for (std::string t; tokens >> t;) fields.push_back(t);
    if (fields.empty()) continue;
    const std::string where = path + ", line " + std::to_string(line_number) + ": ";
    if (fields.size() != 2 && fields.size() != 3)
      throw Usage_error(where + "expected `birth death` or `vertex birth death`, found " +
                        std::to_string(fields.size()) + " fields");
    if (columns == 0) columns = fields.size();
    if (fields.size() != columns) throw Usage_error(where + "the lines do not all have the same number of fields");
    if (columns == 3) {
      if (base_vertex.empty()) base_vertex = fields[0];
      if (fields[0] != base_vertex)
        throw Usage_error(where + "the file holds the diagrams of several base vertices (" + base_vertex + " and " +
                          fields[0] + "); give the diagram of one");
    }
    CGAL::Topological_signatures_3::Persistence_point p;
    const Number birth = parse_number(fields[columns - 2], p.birth), death = parse_number(fields[columns - 1], p.death);
    if (birth != Number::ok || death != Number::ok)
      throw Usage_error(where + (birth == Number::too_large || death == Number::too_large
                                     ? "a value beyond the range of a double: \""
                                     : "not a number: \"") +
                        fields[columns - 2] + " " + fields[columns - 1] + "\"");
    if (std::isnan(p.birth) || std::isnan(p.death)) throw Usage_error(where + "NaN coordinate");
    if (!std::isfinite(p.birth)) throw Usage_error(where + "the birth must be finite");
    // Beyond this, differences of coordinates (the matching costs) overflow.
    if (std::abs(p.birth) > 1e150 || (std::isfinite(p.death) && std::abs(p.death) > 1e150))
      throw Usage_error(where + "a value beyond 1e150 in magnitude (the differences the bottleneck distance takes would overflow)");
    if (p.death < p.birth) throw Usage_error(where + "death < birth: the point lies below the diagonal");
    diagram.push_back(p);
  }
  if (in.bad()) throw Usage_error("cannot read " + path);
  return diagram; // possibly empty: the empty diagram (of other tools; ours always have the essential point)
}

std::string format_number(double x)
{
  if (x == std::numeric_limits<double>::infinity()) return "inf";
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.17g", x);
  return buffer;
}

} // namespace toposig
