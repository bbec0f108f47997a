// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#include "Signature_radii.h"

#include "Text_input.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <sstream>

namespace toposig {

std::string signature_radius_text(double radius)
{
  if (std::isinf(radius)) return "global";
  // The shortest of the precisions that read back the same: 1000, not 1e+03
  // (17 digits always do).  strtod, not stod: a rounding past the largest
  // double reads as infinity instead of throwing.
  std::string best;
  for (int digits = 1; digits <= 17; ++digits) {
    std::ostringstream text;
    text.precision(digits);
    text << radius;
    const std::string t = text.str();
    if (std::strtod(t.c_str(), nullptr) == radius && (best.empty() || t.size() < best.size())) best = t;
  }
  return best;
}

std::vector<double> parse_signature_radii(const std::string& text, const std::string& source)
{
  const std::string what = source + " (global, or ball radii in (0, " + signature_radius_text(max_signature_radius) +
                           "] relative to the mesh's mean eccentricity, separated by commas)";
  std::vector<double> radii;
  for (const std::string& item : comma_separated_items(text)) {
    if (item.empty()) throw Usage_error(what + ": an empty item in \"" + text + "\"");
    double r = std::numeric_limits<double>::infinity();
    if (item != "global") {
      // strtod skips leading blanks, which the item may not have.
      char* end = nullptr;
      r = std::isspace(static_cast<unsigned char>(item.front())) ? 0. : std::strtod(item.c_str(), &end);
      if (end != item.c_str() + item.size() || !(r > 0) || !(r <= max_signature_radius))
        throw Usage_error(what + ": \"" + item + "\" is not global nor a number in that range");
    }
    if (std::find(radii.begin(), radii.end(), r) != radii.end())
      throw Usage_error(what + ": " + signature_radius_text(r) + " is given twice");
    radii.push_back(r);
  }
  if (radii.size() > max_signature_radii)
    throw Usage_error(what + ": at most " + std::to_string(max_signature_radii) + " radii");
  return radii;
}

} // namespace toposig
