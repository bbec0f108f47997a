// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#include "Signature_radii.h"

#include "Command_line.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace toposig {

std::string signature_radius_text(double radius)
{
  if (std::isinf(radius)) return "global";
  for (int digits = 1;; ++digits) {
    std::ostringstream text;
    text.precision(digits);
    text << radius;
    if (digits >= 17 || std::stod(text.str()) == radius) return text.str();
  }
}

std::vector<double> parse_signature_radii(const std::string& text, const std::string& source)
{
  const std::string what =
      source + " (global, or ball radii > 0 relative to the mesh's mean eccentricity, separated by commas)";
  std::vector<double> radii;
  std::istringstream is(text);
  for (std::string item; std::getline(is, item, ',');) {
    double r = std::numeric_limits<double>::infinity();
    if (item != "global") {
      std::size_t used = 0;
      try {
        r = std::stod(item, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used == 0 || used != item.size() || !(r > 0) || !std::isfinite(r))
        throw Usage_error(what + ": \"" + item + "\" is not global nor a finite number above 0");
    }
    if (std::find(radii.begin(), radii.end(), r) != radii.end())
      throw Usage_error(what + ": " + signature_radius_text(r) + " is given twice");
    radii.push_back(r);
  }
  if (radii.empty() || text.back() == ',') throw Usage_error(what + ": an empty item in \"" + text + "\"");
  if (radii.size() > max_signature_radii)
    throw Usage_error(what + ": at most " + std::to_string(max_signature_radii) + " radii");
  return radii;
}

} // namespace toposig
