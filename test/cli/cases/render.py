# Copyright (c) 2026 The Topological_signatures_3 authors.
# SPDX-License-Identifier: LGPL-3.0-or-later
"""toposig render: a PNG of the mesh coloured by a signature component, face labels, position or
position through a map, when toposig is built with cairo (src/CMakeLists.txt); without it, the
command says so."""
import dataclasses

from cli_case import DATA, OUT, TOOL, Case, different_files, png_of_size, tool, write
from cases.paths import KNOT

TETRA = f"{DATA}/tetrahedron.off"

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
    # Other colourings: face labels, position, position through a map; the colours follow the input.
    Case("render_labels", [TOOL, "render", TETRA, "--labels", "two.labels", "-o", f"{OUT}/labels2.png"], 0,
         setup=[write("one.labels", "0\n0\n0\n0\n"), write("two.labels", "0\n1\n0\n1\n"),
                tool("render", TETRA, "--labels", "one.labels", "-o", f"{OUT}/labels1.png")],
         then=[png_of_size("labels2.png"), different_files("labels1.png", "labels2.png")]),
    Case("render_position", [TOOL, "render", KNOT, "--position", "--size", "300,200", "-o", f"{OUT}/position.png"], 0,
         then=[png_of_size("position.png", 300, 200)]),
    Case("render_map", [TOOL, "render", TETRA, "--map", "reversed.map", "--target", TETRA, "-o", f"{OUT}/rev.png"], 0,
         setup=[write("identity.map", "0\n1\n2\n3\n"), write("reversed.map", "3\n2\n1\n0\n"),
                tool("render", TETRA, "--map", "identity.map", "--target", TETRA, "-o", f"{OUT}/id.png")],
         then=[png_of_size("rev.png"), different_files("id.png", "rev.png")]),
    Case("render_map_needs_target", [TOOL, "render", "--map", "m.map", "-o", f"{OUT}/never.png"],
         2, stderr=r"--map requires --target"),
    Case("render_labels_exclude_color_by", [TOOL, "render", "--labels", "x.labels", "--color-by", "1", "-o",
                                            f"{OUT}/never.png"], 2, stderr=r"--color-by excludes --labels"),
    Case("render_labels_count", [TOOL, "render", TETRA, "--labels", "three.labels", "-o", f"{OUT}/never.png"],
         2, setup=[write("three.labels", "0\n1\n0\n")], stderr=r"three.labels: 3 labels for a mesh of 4 faces",
         leaves_no=["never.png*"]),
    Case("render_map_out_of_range", [TOOL, "render", TETRA, "--map", "far.map", "--target", TETRA, "-o",
                                     f"{OUT}/never.png"], 2, setup=[write("far.map", "0\n1\n2\n9\n")],
         stderr=r"far.map", leaves_no=["never.png*"]),
]

CASES = [dataclasses.replace(case, requires="cairo") for case in CAIRO_CASES] + [
    Case("render_without_cairo", [TOOL, "render", "-o", f"{OUT}/never.png"],
         1, stderr=r"toposig render: error: this toposig was built without cairo", requires="no cairo"),
]
