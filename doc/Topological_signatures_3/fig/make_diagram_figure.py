#!/usr/bin/env python3
"""Draws a persistence diagram as an SVG file, with the standard library only.

Input: the output of `toposig diagrams`, one point per line, `vertex birth death`,
the death written `inf` for the essential point.  Lines that are empty or start
with `#` are skipped.  When the input holds the diagrams of several base vertices,
the one of `--vertex` is drawn (default: the first vertex of the input).

The figure of the user manual is made by (from the root of the work tree, with
the tool built in `build/`):

    build/src/toposig diagrams --vertices 0 \
      | python3 doc/Topological_signatures_3/fig/make_diagram_figure.py \
          -o doc/Topological_signatures_3/fig/diagram_hand.svg

The output depends only on the input and the options, so regenerating the figure
from the same diagram gives the same file.
"""

import argparse
import math
import sys

# Figure geometry, in SVG user units (pixels).
WIDTH, HEIGHT = 640, 620
LEFT, RIGHT_OF_PLOT = 90, 500      # x range of the plot area
TOP_OF_PLOT, BOTTOM = 150, 560      # y range of the finite part of the plot area
INF_Y = 105                         # y of the dashed "+inf" line
COLORBAR_X, COLORBAR_W = 545, 16

# A perceptually ordered palette (samples of viridis), interpolated linearly.
PALETTE = [(68, 1, 84), (59, 82, 139), (33, 145, 140), (94, 201, 98), (253, 231, 37)]
ESSENTIAL_COLOR = "#d62728"


def read_points(stream):
    """Returns the list of (vertex, birth, death) read from `stream`."""
    points = []
    for number, line in enumerate(stream, 1):
        line = line.strip()
        if not line or line.startswith("#"):
            continue
        fields = line.split()
        if len(fields) != 3:
            raise ValueError("line %d: expected `vertex birth death`, got %r" % (number, line))
        vertex = int(fields[0])
        birth, death = float(fields[1]), float(fields[2])
        if math.isnan(birth) or math.isnan(death) or math.isinf(birth):
            raise ValueError("line %d: birth must be finite and death a number or inf" % number)
        if death < birth:
            raise ValueError("line %d: the point lies below the diagonal (death < birth)" % number)
        points.append((vertex, birth, death))
    return points


def nice_step(span, target_ticks=5):
    """A tick step of the form 1, 2 or 5 times a power of ten."""
    raw = span / target_ticks
    power = 10 ** math.floor(math.log10(raw))
    for factor in (1, 2, 5, 10):
        if factor * power >= raw:
            return factor * power
    return 10 * power


def axis_range(values, from_zero):
    lo, hi = min(values), max(values)
    if from_zero:
        lo = min(lo, 0.0)
    if hi == lo:
        hi = lo + 1.0
    step = nice_step(hi - lo)
    lo = math.floor(lo / step + 1e-9) * step
    hi = math.ceil(hi / step - 1e-9) * step
    return lo, hi, step


def color_of(t):
    """Palette colour at t in [0, 1], as `#rrggbb`."""
    t = min(max(t, 0.0), 1.0) * (len(PALETTE) - 1)
    i = min(int(t), len(PALETTE) - 2)
    u = t - i
    rgb = [round(a + (b - a) * u) for a, b in zip(PALETTE[i], PALETTE[i + 1])]
    return "#%02x%02x%02x" % tuple(rgb)


def fmt(x):
    """Short decimal for tick labels."""
    s = ("%.6f" % x).rstrip("0").rstrip(".")
    return "0" if s in ("-0", "") else s


def fmt_value(x):
    return "+inf" if math.isinf(x) else "%.6g" % x


def escape(text):
    return text.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;")


def colour_bar(w, p_min, p_max):
    """Draws the colour bar of the persistence of the finite points."""
    bar_top, bar_bottom = TOP_OF_PLOT, BOTTOM
    w('<defs><linearGradient id="persistence" x1="0" y1="1" x2="0" y2="0">')
    for k in range(len(PALETTE)):
        t = k / (len(PALETTE) - 1)
        w('<stop offset="%g" stop-color="%s"/>' % (t, color_of(t)))
    w('</linearGradient></defs>')
    w('<rect x="%g" y="%g" width="%g" height="%g" fill="url(#persistence)" stroke="#000" stroke-width="0.6"/>'
      % (COLORBAR_X, bar_top, COLORBAR_W, bar_bottom - bar_top))
    for value, y in ((p_max, bar_top), (p_min, bar_bottom)):
        w('<text x="%g" y="%g" font-size="11" dominant-baseline="middle">%s</text>'
          % (COLORBAR_X + COLORBAR_W + 4, y, "%.3g" % value))
    w('<text x="0" y="0" font-size="12" text-anchor="middle" transform="translate(%g %g) rotate(-90)">'
      'persistence = death - birth</text>' % (COLORBAR_X - 8, (bar_top + bar_bottom) / 2))


def make_svg(points, title, subtitle, from_zero):
    finite = [(b, d) for _, b, d in points if not math.isinf(d)]
    essential = [b for _, b, d in points if math.isinf(d)]
    values = [b for b, _ in finite] + [d for _, d in finite] + essential
    lo, hi, step = axis_range(values, from_zero)

    def px(x):
        return LEFT + (x - lo) / (hi - lo) * (RIGHT_OF_PLOT - LEFT)

    def py(y):
        return BOTTOM - (y - lo) / (hi - lo) * (BOTTOM - TOP_OF_PLOT)

    persistences = [d - b for b, d in finite]
    p_min = min(persistences) if persistences else 0.0
    p_max = max(persistences) if persistences else 1.0
    p_span = (p_max - p_min) or 1.0

    out = []
    w = out.append
    w('<?xml version="1.0" encoding="UTF-8"?>')
    w('<svg xmlns="http://www.w3.org/2000/svg" width="%d" height="%d" viewBox="0 0 %d %d" '
      'font-family="DejaVu Sans, Helvetica, Arial, sans-serif">' % (WIDTH, HEIGHT, WIDTH, HEIGHT))
    w('<title>%s</title>' % escape(title))
    w('<desc>Made by make_diagram_figure.py from the output of toposig diagrams. '
      'Abscissa: birth f(s) (value at the saddle); ordinate: death f(p) (value at the peak); '
      'essential point (eccentricity, +inf) on the dashed line.</desc>')
    w('<rect x="0" y="0" width="%d" height="%d" fill="white"/>' % (WIDTH, HEIGHT))

    # Title.
    w('<text x="%g" y="32" font-size="18" font-weight="bold" text-anchor="middle">%s</text>'
      % (WIDTH / 2, escape(title)))
    if subtitle:
        w('<text x="%g" y="54" font-size="12" text-anchor="middle" fill="#444">%s</text>'
          % (WIDTH / 2, escape(subtitle)))

    # Plot frame, grid and ticks.
    w('<rect x="%g" y="%g" width="%g" height="%g" fill="none" stroke="#000" stroke-width="1"/>'
      % (LEFT, TOP_OF_PLOT, RIGHT_OF_PLOT - LEFT, BOTTOM - TOP_OF_PLOT))
    n_ticks = int(round((hi - lo) / step))
    for k in range(n_ticks + 1):
        v = lo + k * step
        x, y = px(v), py(v)
        if 0 < k < n_ticks:
            w('<line x1="%.2f" y1="%g" x2="%.2f" y2="%g" stroke="#e6e6e6" stroke-width="1"/>'
              % (x, TOP_OF_PLOT, x, BOTTOM))
            w('<line x1="%g" y1="%.2f" x2="%g" y2="%.2f" stroke="#e6e6e6" stroke-width="1"/>'
              % (LEFT, y, RIGHT_OF_PLOT, y))
        w('<line x1="%.2f" y1="%g" x2="%.2f" y2="%g" stroke="#000"/>' % (x, BOTTOM, x, BOTTOM + 5))
        w('<text x="%.2f" y="%g" font-size="12" text-anchor="middle">%s</text>' % (x, BOTTOM + 20, fmt(v)))
        w('<line x1="%g" y1="%.2f" x2="%g" y2="%.2f" stroke="#000"/>' % (LEFT - 5, y, LEFT, y))
        w('<text x="%g" y="%.2f" font-size="12" text-anchor="end" dominant-baseline="middle">%s</text>'
          % (LEFT - 8, y, fmt(v)))

    # Axis labels.
    w('<text x="%g" y="%g" font-size="14" text-anchor="middle">birth = f(s), value at the saddle s</text>'
      % ((LEFT + RIGHT_OF_PLOT) / 2, BOTTOM + 45))
    w('<text x="0" y="0" font-size="14" text-anchor="middle" transform="translate(%g %g) rotate(-90)">'
      'death = f(p), value at the peak p</text>' % (LEFT - 55, (TOP_OF_PLOT + BOTTOM) / 2))

    # Diagonal.
    w('<line x1="%g" y1="%g" x2="%g" y2="%g" stroke="#888" stroke-width="1.2"/>'
      % (px(lo), py(lo), px(hi), py(hi)))
    # Its label, along it and below it (no point lies below the diagonal).
    xm, ym = px(lo + 0.8 * (hi - lo)), py(lo + 0.8 * (hi - lo))
    angle = -math.degrees(math.atan2(BOTTOM - TOP_OF_PLOT, RIGHT_OF_PLOT - LEFT))
    w('<text x="0" y="0" font-size="12" fill="#666" text-anchor="middle" '
      'transform="translate(%.2f %.2f) rotate(%.2f) translate(0 16)">diagonal: birth = death</text>'
      % (xm, ym, angle))

    # The line at infinity.
    w('<line x1="%g" y1="%g" x2="%g" y2="%g" stroke="#000" stroke-width="1" stroke-dasharray="6 4"/>'
      % (LEFT, INF_Y, RIGHT_OF_PLOT, INF_Y))
    w('<text x="%g" y="%g" font-size="13" text-anchor="end" dominant-baseline="middle">+inf</text>'
      % (LEFT - 8, INF_Y))

    # Finite points, the most persistent drawn last (on top).
    for b, d in sorted(finite, key=lambda q: (q[1] - q[0], q[0], q[1])):
        c = color_of((d - b - p_min) / p_span)
        w('<circle cx="%.2f" cy="%.2f" r="5" fill="%s" stroke="#000" stroke-width="0.6">'
          '<title>(%s, %s), persistence %s</title></circle>'
          % (px(b), py(d), c, fmt_value(b), fmt_value(d), fmt_value(d - b)))

    # Essential points, as diamonds on the line at infinity.
    for b in sorted(essential):
        x = px(b)
        w('<path d="M %.2f %.2f L %.2f %.2f L %.2f %.2f L %.2f %.2f Z" fill="%s" stroke="#000" '
          'stroke-width="0.6"><title>essential point (%s, +inf)</title></path>'
          % (x, INF_Y - 7, x + 7, INF_Y, x, INF_Y + 7, x - 7, INF_Y, ESSENTIAL_COLOR, fmt_value(b)))
        left_half = x < (LEFT + RIGHT_OF_PLOT) / 2
        w('<text x="%.2f" y="%g" font-size="12" text-anchor="%s">essential point (ecc = %s, +inf)</text>'
          % (x + 10 if left_half else x - 10, INF_Y - 10, "start" if left_half else "end", "%.4g" % b))

    # Colour bar of the persistence death - birth of the finite points.
    if finite:
        colour_bar(w, p_min, p_max)

    # Legend line under the title.
    w('<text x="%g" y="76" font-size="12" text-anchor="middle" fill="#444">'
      '%d finite point%s (circles, coloured by persistence), %d essential point%s (diamond)</text>'
      % (WIDTH / 2, len(finite), "" if len(finite) == 1 else "s", len(essential),
         "" if len(essential) == 1 else "s"))
    w('</svg>')
    return "\n".join(out) + "\n"


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("input", nargs="?", default="-",
                        help="output of `toposig diagrams` (default: standard input)")
    parser.add_argument("-o", "--output", default="-", help="SVG file to write (default: standard output)")
    parser.add_argument("--vertex", type=int, help="base vertex to draw (default: the first of the input)")
    parser.add_argument("--title", help="title (default: `Persistence diagram of base vertex V`)")
    parser.add_argument("--subtitle", default="hand mesh of the package, Dijkstra distances, raw units",
                        help="line under the title")
    parser.add_argument("--from-zero", action="store_true", help="start both axes at 0")
    args = parser.parse_args(argv)

    if args.input == "-":
        points = read_points(sys.stdin)
    else:
        with open(args.input) as stream:
            points = read_points(stream)
    if not points:
        parser.error("the input holds no point")
    vertex = points[0][0] if args.vertex is None else args.vertex
    points = [p for p in points if p[0] == vertex]
    if not points:
        parser.error("the input holds no point of vertex %d" % vertex)
    title = args.title or "Persistence diagram of base vertex %d" % vertex
    svg = make_svg(points, title, args.subtitle, args.from_zero)

    if args.output == "-":
        sys.stdout.write(svg)
    else:
        with open(args.output, "w") as stream:
            stream.write(svg)
    return 0


if __name__ == "__main__":
    sys.exit(main())
