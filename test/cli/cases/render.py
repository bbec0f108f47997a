# Copyright (c) 2026 The Topological_signatures_3 authors.
# SPDX-License-Identifier: LGPL-3.0-or-later
"""toposig render: a PNG of the mesh coloured by a signature component, when toposig is built with
cairo (src/CMakeLists.txt); without it, the command says so."""
import dataclasses

from cli_case import DATA, OUT, TOOL, Case, png_of_size
from cases.paths import KNOT

CAIRO_CASES = [
    Case("render_help", [TOOL, "render", "--help"], 0, stdout=r"usage: toposig render"),
    Case("render_png", [TOOL, "render", "-o", f"{OUT}/hand.png"], 0, then=[png_of_size("hand.png")]),
    Case("render_options", [TOOL, "render", KNOT, "--dim", "3", "--color-by", "2", "--no-log", "--view", "1,0.5,0",
                            "--size", "320,240", "--edges", "-o", f"{OUT}/knot.PNG"], 0,
         then=[png_of_size("knot.PNG", 320, 240)]),
    Case("render_quads", [TOOL, "render", f"{DATA}/torus_quad.off", "--edges", "-o", f"{OUT}/quads.png"], 0,
         then=[png_of_size("quads.png")]),
    Case("render_not_png", [TOOL, "render", "-o", f"{OUT}/r.svg"],
         2, stderr=r"-o .*r.svg: the output must be a .png file"),
    Case("render_no_output", [TOOL, "render"], 2, stderr=r"-o FILE.png is needed"),
    Case("render_color_by_range", [TOOL, "render", "--color-by", "10", "-o", f"{OUT}/never.png"],
         2, stderr=r"--color-by 10 is out of range: the signatures have 10 components"),
    Case("render_zero_view", [TOOL, "render", "--view", "0,0,0", "-o", f"{OUT}/never.png"],
         2, stderr=r'--view must be a nonzero direction, not "0,0,0"'),
    Case("render_bad_view", [TOOL, "render", "--view", "1,2", "-o", f"{OUT}/never.png"],
         2, stderr=r"--view takes 3 comma-separated values"),
    Case("render_bad_size", [TOOL, "render", "--size", "600,10", "-o", f"{OUT}/never.png"],
         2, stderr=r"--size must be between 200 and 8192 pixels"),
]

CASES = [dataclasses.replace(case, requires="cairo") for case in CAIRO_CASES] + [
    Case("render_without_cairo", [TOOL, "render", "-o", f"{OUT}/never.png"],
         1, stderr=r"toposig render: error: this toposig was built without cairo", requires="no cairo"),
]
