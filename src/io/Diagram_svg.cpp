// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#include "Diagram_svg.h"

#include "Array_io.h"
#include "Page_data.h"
#include "Text_input.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <limits>
#include <utility>
#include <vector>

namespace toposig {

namespace TS = CGAL::Topological_signatures_3;

namespace {

// Coordinates and sizes in the SVG: 3 digits are plenty at this resolution.
std::string px(double x)
{
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.2f", x);
  return buffer;
}

std::string hex(const Rgb& c)
{
  char buffer[8];
  std::snprintf(buffer, sizeof buffer, "#%02x%02x%02x", c.r, c.g, c.b);
  return buffer;
}

/// A step 1, 2 or 5 times a power of ten giving about `wanted` ticks over [0, high].
double tick_step(double high, int wanted)
{
  const double raw = high / wanted;
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0})
    if (m * power >= raw) return m * power;
  return 10 * power;
}

/// A tick value with no more digits than the step needs.
std::string tick_label(double value, double step)
{
  const int decimals = (std::max)(0, -static_cast<int>(std::floor(std::log10(step) + 1e-9)));
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  return buffer;
}

} // namespace

void write_diagram_svg(std::ostream& out, const TS::Persistence_diagram& diagram, bool use_log,
                       const std::string& title)
{
  auto scaled = [&](double t) { return use_log ? std::log1p(t) : t; };
  std::vector<std::pair<double, double> > finite; // (birth, death), scaled
  std::vector<double> essential;                  // births, scaled
  double high = 0, top_persistence = 0;
  for (const TS::Persistence_point& p : diagram) {
    const double b = scaled(p.birth);
    high = (std::max)(high, b);
    if (p.is_essential()) {
      essential.push_back(b);
    } else {
      const double d = scaled(p.death);
      finite.emplace_back(b, d);
      high = (std::max)(high, d);
      top_persistence = (std::max)(top_persistence, d - b);
    }
  }
  if (!(high > 0)) high = 1;
  // Values the axes cannot span (subnormal, or so large that the rounded-up
  // axis end overflows) would make the tick loops below endless.
  if (!(high >= DBL_MIN && high <= DBL_MAX / 16))
    throw Usage_error("cannot plot a diagram whose largest value is " + std::to_string(high) +
                      ": outside the range the axes can span");
  const double step = tick_step(high, 6);
  const int ticks = static_cast<int>(std::ceil(high / step - 1e-9));
  high = ticks * step;

  // Layout: the title, the "+inf" line, then the square plot area; the colour
  // legend on its right.
  const double left = 90, top = 110, size = 420, width = 660, height = 620;
  auto sx = [&](double v) { return left + v / high * size; };
  auto sy = [&](double v) { return top + size - v / high * size; };
  const double inf_y = top - 30;

  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height
      << "\" viewBox=\"0 0 " << width << ' ' << height << "\" font-family=\"sans-serif\" font-size=\"13\">\n"
      << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      << "<text x=\"" << px(width / 2) << "\" y=\"32\" text-anchor=\"middle\" font-size=\"16\">"
      << xml_escaped(title) << "</text>\n";

  // Grid, ticks and numbers.
  out << "<g stroke=\"#e4e4e4\" stroke-width=\"1\">\n";
  for (int k = 1; k <= ticks; ++k) {
    const double v = k * step;
    out << "<line x1=\"" << px(sx(v)) << "\" y1=\"" << px(sy(0)) << "\" x2=\"" << px(sx(v)) << "\" y2=\""
        << px(sy(high)) << "\"/>\n<line x1=\"" << px(sx(0)) << "\" y1=\"" << px(sy(v)) << "\" x2=\""
        << px(sx(high)) << "\" y2=\"" << px(sy(v)) << "\"/>\n";
  }
  out << "</g>\n<g stroke=\"black\" stroke-width=\"1\">\n";
  for (int k = 0; k <= ticks; ++k) {
    const double v = k * step;
    out << "<line x1=\"" << px(sx(v)) << "\" y1=\"" << px(sy(0)) << "\" x2=\"" << px(sx(v)) << "\" y2=\""
        << px(sy(0) + 5) << "\"/>\n<line x1=\"" << px(sx(0) - 5) << "\" y1=\"" << px(sy(v)) << "\" x2=\""
        << px(sx(0)) << "\" y2=\"" << px(sy(v)) << "\"/>\n";
  }
  out << "</g>\n";
  for (int k = 0; k <= ticks; ++k) {
    const double v = k * step;
    out << "<text x=\"" << px(sx(v)) << "\" y=\"" << px(sy(0) + 20) << "\" text-anchor=\"middle\">"
        << tick_label(v, step) << "</text>\n<text x=\"" << px(sx(0) - 9) << "\" y=\"" << px(sy(v) + 4)
        << "\" text-anchor=\"end\">" << tick_label(v, step) << "</text>\n";
  }
  out << "<rect x=\"" << px(left) << "\" y=\"" << px(top) << "\" width=\"" << px(size) << "\" height=\"" << px(size)
      << "\" fill=\"none\" stroke=\"black\"/>\n"
      << "<line x1=\"" << px(sx(0)) << "\" y1=\"" << px(sy(0)) << "\" x2=\"" << px(sx(high)) << "\" y2=\""
      << px(sy(high)) << "\" stroke=\"#777\" stroke-width=\"1\"/>\n";

  const std::string scale = use_log ? ", log(1 + t)" : "";
  out << "<text x=\"" << px(left + size / 2) << "\" y=\"" << px(top + size + 48)
      << "\" text-anchor=\"middle\">birth (radius where the hole appears)" << scale << "</text>\n"
      << "<text transform=\"translate(" << px(left - 58) << ' ' << px(top + size / 2)
      << ") rotate(-90)\" text-anchor=\"middle\">death (radius where it is filled)" << scale << "</text>\n";

  // The essential point(s): death +infinity, on a line of their own above the plot.
  out << "<line x1=\"" << px(left) << "\" y1=\"" << px(inf_y) << "\" x2=\"" << px(left + size) << "\" y2=\""
      << px(inf_y) << "\" stroke=\"black\" stroke-dasharray=\"6 4\"/>\n"
      << "<text x=\"" << px(left - 9) << "\" y=\"" << px(inf_y + 4) << "\" text-anchor=\"end\">+inf</text>\n";
  for (double b : essential) {
    const double x = sx(b), r = 6;
    out << "<path d=\"M" << px(x) << ' ' << px(inf_y - r) << " L" << px(x + r) << ' ' << px(inf_y) << " L" << px(x)
        << ' ' << px(inf_y + r) << " L" << px(x - r) << ' ' << px(inf_y) << " Z\" fill=\"#c0392b\" stroke=\"black\" "
        << "stroke-width=\"0.6\"><title>essential: birth " << b << "</title></path>\n";
  }

  // The finite points, the most persistent drawn last (on top).
  std::sort(finite.begin(), finite.end(), [](const std::pair<double, double>& a, const std::pair<double, double>& b) {
    return a.second - a.first < b.second - b.first;
  });
  out << "<g stroke=\"black\" stroke-width=\"0.4\">\n";
  for (const auto& p : finite) {
    const double t = top_persistence > 0 ? (p.second - p.first) / top_persistence : 0;
    out << "<circle cx=\"" << px(sx(p.first)) << "\" cy=\"" << px(sy(p.second)) << "\" r=\"4\" fill=\""
        << hex(viridis(t)) << "\"/>\n";
  }
  out << "</g>\n";

  // Colour legend: a vertical viridis bar, persistence 0 at the bottom.
  const double bar_x = left + size + 40, bar_top = top + 40, bar_height = 200, bar_width = 16;
  out << "<defs><linearGradient id=\"persistence\" x1=\"0\" y1=\"1\" x2=\"0\" y2=\"0\">\n";
  for (int k = 0; k <= 10; ++k)
    out << "<stop offset=\"" << px(k / 10.0) << "\" stop-color=\"" << hex(viridis(k / 10.0)) << "\"/>\n";
  char top_label[32];
  std::snprintf(top_label, sizeof top_label, "%.3g", top_persistence);
  out << "</linearGradient></defs>\n"
      << "<text x=\"" << px(bar_x - 4) << "\" y=\"" << px(bar_top - 24) << "\">persistence</text>\n"
      << "<text x=\"" << px(bar_x - 4) << "\" y=\"" << px(bar_top - 10)
      << "\" font-size=\"11\">(death - birth)</text>\n"
      << "<rect x=\"" << px(bar_x) << "\" y=\"" << px(bar_top) << "\" width=\"" << px(bar_width) << "\" height=\""
      << px(bar_height) << "\" fill=\"url(#persistence)\" stroke=\"black\" stroke-width=\"0.6\"/>\n"
      << "<text x=\"" << px(bar_x + bar_width + 6) << "\" y=\"" << px(bar_top + 5) << "\">" << top_label << "</text>\n"
      << "<text x=\"" << px(bar_x + bar_width + 6) << "\" y=\"" << px(bar_top + bar_height + 4) << "\">0</text>\n"
      << "<text x=\"" << px(bar_x - 4) << "\" y=\"" << px(bar_top + bar_height + 30) << "\" font-size=\"11\">"
      << finite.size() << " finite point" << (finite.size() == 1 ? "" : "s") << "</text>\n"
      << "</svg>\n";
}

} // namespace toposig
