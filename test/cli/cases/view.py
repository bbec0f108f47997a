# Copyright (c) 2026 The Topological_signatures_3 authors.
# SPDX-License-Identifier: LGPL-3.0-or-later
"""toposig view: a self-contained HTML page whose data equal the tool's outputs, and one line and
status 2 with no page written on bad input.  The page itself is tested in browsers (test/browser)."""
import dataclasses

from cli_case import DATA, EXAMPLES, OUT, TOOL, Case, script, tool, write

TETRA = f"{DATA}/tetrahedron.off"
HAND = f"{EXAMPLES}/hand.off"

THREE_CASES = [
    Case("view_help", [TOOL, "view", "--help"], 0, stdout=r"usage: toposig view"),
    Case("view_page", [TOOL, "view", "-o", "hand.html", "--quiet"], 0,
         setup=[tool("signatures", HAND, "--quiet", "-o", "hand.csv")],
         then=[script("check_view_page.py", "hand.html", "--vertices", "1197", "--signatures", "hand.csv",
                      prints=r"page ok: 1197 vertices, 2390 triangles")]),
    Case("view_options", [TOOL, "view", TETRA, "--dim", "3", "--no-log", "--ecc", "--vertex", "2", "-o", "t.HTML"],
         0, setup=[tool("signatures", TETRA, "--dim", "3", "--no-log", "--ecc", "-o", "t.csv")],
         then=[script("check_view_page.py", "t.HTML", "--vertices", "4", "--dim", "3", "--signatures", "t.csv")]),
    Case("view_heat", [TOOL, "view", f"{DATA}/sphere.off", "--distance", "heat", "-o", "heat.html"], 0,
         setup=[tool("diagrams", f"{DATA}/sphere.off", "--distance", "heat", stdout_to="heat.txt")],
         then=[script("check_view_page.py", "heat.html", "--vertices", "162", "--diagrams", "heat.txt")]),
    Case("view_quads", [TOOL, "view", f"{DATA}/torus_quad.off", "-o", "quads.html"], 0,
         then=[script("check_view_page.py", "quads.html", "--vertices", "25", prints=r"50 triangles")]),
    Case("view_labels_and_map", [TOOL, "view", TETRA, "--labels", "two.labels", "--map", "reversed.map", "--target",
                                 TETRA, "-o", "both.html"], 0,
         setup=[write("two.labels", "0\n1\n0\n1\n"), write("reversed.map", "3\n2\n1\n0\n")],
         then=[script("check_view_page.py", "both.html", "--vertices", "4", "--labels", "two.labels", "--map",
                      "reversed.map", "--target-vertices", "4")]),
    # Bad input: one line naming the problem, status 2, no page.
    Case("view_no_output", [TOOL, "view"], 2, stderr=r"--output is required"),
    Case("view_not_html", [TOOL, "view", "-o", "page.htm"], 2, stderr=r"the output must be a .html file",
         leaves_no=["page.htm*"]),
    Case("view_unreadable_mesh", [TOOL, "view", f"{DATA}/bad/garbage.off", "-o", "never.html"], 2,
         stderr=r"garbage.off", leaves_no=["never.html*"]),
    Case("view_missing_mesh", [TOOL, "view", "missing.off", "-o", "never.html"], 2,
         stderr=r"missing.off", leaves_no=["never.html*"]),
    Case("view_no_faces", [TOOL, "view", "edges.off", "-o", "never.html"], 2,
         setup=[write("edges.off", "OFF\n2 0 0\n0 0 0\n1 0 0\n")], stderr=r"edges.off", leaves_no=["never.html*"]),
    Case("view_labels_count", [TOOL, "view", TETRA, "--labels", "three.labels", "-o", "never.html"], 2,
         setup=[write("three.labels", "0\n1\n0\n")], stderr=r"three.labels: 3 labels for a mesh of 4 faces",
         leaves_no=["never.html*"]),
    Case("view_map_out_of_range", [TOOL, "view", TETRA, "--map", "far.map", "--target", TETRA, "-o", "never.html"],
         2, setup=[write("far.map", "0\n1\n2\n9\n")], stderr=r"far.map", leaves_no=["never.html*"]),
    Case("view_map_needs_target", [TOOL, "view", "--map", "m.map", "-o", "never.html"], 2,
         stderr=r"--map requires --target"),
    Case("view_vertex_out_of_range", [TOOL, "view", TETRA, "--vertex", "4", "-o", "never.html"], 2,
         stderr=r"--vertex 4 is out of range: .*tetrahedron.off has 4 vertices, 0 to 3", leaves_no=["never.html*"]),
    Case("view_bad_distance", [TOOL, "view", "--distance", "boost-dijkstra", "-o", "never.html"], 2,
         stderr=r"--distance"),
    Case("view_unwritable", [TOOL, "view", TETRA, "-o", "no/such/folder/page.html"], 2, stderr=r"page.html"),
]

CASES = [dataclasses.replace(case, requires="three.js") for case in THREE_CASES] + [
    Case("view_without_three", [TOOL, "view", "-o", "never.html"], 1,
         stderr=r"toposig view: error: this toposig was built without three.js", requires="no three.js"),
]
