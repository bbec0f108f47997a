# Copyright (c) 2026 The Topological_signatures_3 authors.
# SPDX-License-Identifier: LGPL-3.0-or-later
"""Reading meshes: toposig info, the readers' messages on the hostile corpus test/data/bad, meshes
that are not manifold surfaces, large valences."""
import os

from cli_case import DATA, OUT, TOOL, Case, data_folder, same_files, script, tool
from cases.paths import BAD, ELEPHANT, KNOT, LARGE, TETRA_OUTWARD

# The hostile corpus, by name without extension (as the ctest names have them).
BAD_FILES = {name.split(".")[0]: name for name in sorted(os.listdir(os.path.join(data_folder(), "bad")))}
# The files of the corpus that `signatures --distance exact` reads but refuses as a computation.
REFUSED_BY_EXACT = {"zero_area_face": 1}

def refused_by_info(name, file, message):
    """`toposig info` on the file of the hostile corpus: status 2 and `message` (a regular expression)."""
    return Case(name, [TOOL, "info", f"{BAD}/{file}"], 2, stderr=message)


CASES = [
    # toposig info: genus of closed connected meshes, and the per-component report
    # when the genus of the whole is not defined.
    Case("info_help", [TOOL, "info", "--help"], 0, stdout=r"usage: toposig info"),
    Case("info_genus_0_sphere", [TOOL, "info", f"{DATA}/sphere.off"],
         0, stdout=r"\nconnected components: 1\nboundary loops: 0\nEuler characteristic: 2\ngenus: 0\n"),
    # What info foresees is what the backends do: heat refuses an isolated vertex.
    Case("info_isolated_vertex", [TOOL, "info", f"{DATA}/tetrahedron_isolated_vertex.off"],
         0, stdout=r"\n  isolated vertices: as base vertices they see no other vertex. heat refuses the mesh"),
    Case("info_genus_1_knot", [TOOL, "info", KNOT],
         0, stdout=r"\nboundary loops: 0\nEuler characteristic: 0\ngenus: 1\n"),
    Case("info_genus_2_femur", [TOOL, "info", f"{DATA}/femur.off"],
         0, stdout=r"\nboundary loops: 0\nEuler characteristic: -2\ngenus: 2\n"),
    Case("info_genus_3_elephant", [TOOL, "info", ELEPHANT],
         0, stdout=r"\nboundary loops: 0\nEuler characteristic: -4\ngenus: 3\n"),
    Case("info_quads", [TOOL, "info", f"{DATA}/torus_quad.off"],
         0, stdout=r"^mesh: .*\nvertices: 25\nedges: 50\nfaces: 25 \(25 not triangles, up to 4 sides\)\n(.*\n"
                   r")*genus: 1\n(.*\n)*  polygonal faces: dijkstra and boost-dijkstra ok, exact and heat refuse"),
    Case("info_boundary", [TOOL, "info", f"{DATA}/mesh_with_border.off"],
         0, stdout=r"\nboundary loops: 1\nEuler characteristic: 1\ngenus: not defined for the mesh as a whole "
                   r"\(boundary present\).*\n  component 0: 548 vertices, 1561 edges, 1014 faces, b = 1, chi = 1, "
                   r"genus 0\n(.*\n)*  boundary: "),
    Case("info_default_mesh", [TOOL, "info"], 0, stdout=r"hand.off\nvertices: 1197\n"),
    Case("info_two_meshes", [TOOL, "info", "a.off", "b.off"], 2, stderr=r"more than one mesh"),
    # The messages of the corpus files that name a scale or a count.
    refused_by_info("huge_coordinate_message", "huge_coordinate.off",
                    r"huge_coordinate.off: vertex 1 has coordinate 1e\+120, beyond 1e100 in magnitude: rescale"),
    refused_by_info("tiny_extent_message", "tiny_extent.off",
                    r"tiny_extent.off: the mesh spans 1e-200, below 1e-100"),
    refused_by_info("extra_faces_message", "extra_faces.off",
                    r"extra_faces.off, line 7: more data after the 1 face the header announces"),
    refused_by_info("ply_negative_index_message", "ply_negative_index.ply",
                    r"face 0 uses vertex -1 \(negative\), but the mesh has 3 vertices"),
    # ASCII PLY: a value too many on an element's line is named there (CGAL's reader,
    # which reads words, would shift every value after it).
    refused_by_info("ply_extra_face_value_message", "ply_extra_face_value.ply",
                    r"ply_extra_face_value.ply \(PLY\): line 14: face 0 has more values than its 1 property \(one "
                    r"element per line"),
    refused_by_info("ply_extra_vertex_value_message", "ply_extra_vertex_value.ply",
                    r"ply_extra_vertex_value.ply \(PLY\): line 10: vertex 0 has more values than its 3 properties"),
    refused_by_info("ply_data_after_elements_message", "ply_data_after_elements.ply",
                    r"ply_data_after_elements.ply \(PLY\): line 18: data after the elements the header announces "
                    r"\(wrong counts"),
    refused_by_info("binary_ply_face_count_too_small_message", "binary_ply_face_count_too_small.ply",
                    r"binary_ply_face_count_too_small.ply \(PLY\): 13 bytes after the elements the header announces "
                    r"\(a count too small"),
    # Binary STL: the size must be that of the triangles the header announces.
    refused_by_info("stl_zero_count_message", "stl_zero_count.stl",
                    r"stl_zero_count.stl \(binary STL\): its header announces 0 triangles, 84 bytes, and the file has "
                    r"284 \(a wrong count"),
    refused_by_info("stl_truncated_message", "stl_truncated.stl",
                    r"stl_truncated.stl \(binary STL\): its header announces 4 triangles, 284 bytes, and the file has "
                    r"254 \(truncated\)"),
    refused_by_info("stl_solid_header_wrong_count_message", "stl_solid_header_wrong_count.stl",
                    r"stl_solid_header_wrong_count.stl \(binary STL\): its header announces 3 triangles, 234 bytes, "
                    r"and the file has 284"),
    refused_by_info("stl_neither_message", "stl_neither_ascii_nor_binary.stl",
                    r'stl_neither_ascii_nor_binary.stl: neither an ASCII STL \(text that starts with "solid"\) nor a '
                    r"binary STL"),
    # An ASCII STL after a blank line (CGAL's reader skips leading white space).
    Case("stl_ascii", [TOOL, "info", f"{DATA}/tetrahedron_ascii.stl"],
         0, stdout=r"faces: 4 \(all triangles\)\nconnected components: 1\nboundary loops: 0\n"),
    refused_by_info("ply_missing_value_message", "ply_missing_value.ply",
                    r'ply_missing_value.ply \(PLY\): line 10: vertex 0 ends before its property "z"'),
    refused_by_info("ply_float_overflow_message", "ply_float_overflow.ply",
                    r'ply_float_overflow.ply \(PLY\): line 11: the property "x" of vertex 1 is "1e39", out of the '
                    r"range of float"),
    refused_by_info("obj_zero_index_message", "obj_zero_index.obj",
                    r"obj_zero_index.obj, line 5: face 0 uses vertex 0: OBJ indices start at 1"),
    refused_by_info("obj_huge_index_message", "obj_huge_index.obj",
                    r"obj_huge_index.obj, line 6: face 1 uses vertex 99999999999, but the file has 4 vertices\n"),
    refused_by_info("obj_fractional_index_message", "obj_fractional_index.obj",
                    r'obj_fractional_index.obj, line 6: face 1: "1.5" is not a vertex index'),
    refused_by_info("obj_index_out_of_range_message", "obj_index_out_of_range.obj",
                    r"obj_index_out_of_range.obj, line 8: a face uses vertex 5, but the file has 4 vertices"),
    refused_by_info("obj_negative_index_message", "obj_negative_index.obj",
                    r"obj_negative_index.obj, line 4: face 0 uses vertex -4, but the file has 3 vertices before it"),
    refused_by_info("obj_short_vertex_message", "obj_short_vertex.obj",
                    r"obj_short_vertex.obj, line 3: vertex 2 has fewer than 3 coordinates"),
    refused_by_info("obj_carriage_returns_message", "obj_carriage_returns.obj",
                    r"obj_carriage_returns.obj, line 1: a carriage return inside the line: are the line ends CR alone"),
    refused_by_info("obj_nul_in_number_message", "obj_nul_in_number.obj",
                    r"obj_nul_in_number.obj, line 2: binary data where text was expected \(byte 0x00 at column 4\)"),
    # A binary file named .off is said to be binary, not taken for CR line ends;
    # a word of a file is quoted at most 40 bytes long.
    refused_by_info("off_binary_data_message", "garbage.off",
                    r"garbage.off, line 1: binary data where text was expected \(byte 0x1f at column 9\)"),
    refused_by_info("off_long_word_message", "long_word.off",
                    r'long_word.off, line 3: vertex 0: "x{40}..." is not a number\n$'),
    refused_by_info("obj_call_message", "obj_call.obj",
                    r'obj_call.obj, line 1: "call" \(the statements of another file\) is not supported'),
    refused_by_info("obj_unknown_statement_message", "obj_unknown_statement.obj",
                    r'obj_unknown_statement.obj, line 5: unknown statement "foo"'),
    Case("large_scale_info", [TOOL, "info", LARGE],
         0, stdout=r"edge lengths outside \[1e-60, 1e60\]: dijkstra and boost-dijkstra ok, exact and heat refuse"),
    Case("info_empty_mesh", [TOOL, "info", f"{DATA}/empty_mesh.off"],
         0, stdout=r"boundary loops: 0\nEuler characteristic: 0\ngenus: not defined \(empty mesh\)\n"),
    # Binary OFF, in Geomview's layout (a colour count after each face) and in the one CGAL's reader expects.
    Case("binary_off", [TOOL, "info", f"{DATA}/binary_tetrahedron.off"],
         0, stdout=r"vertices: 4\nedges: 6\nfaces: 4 \(all triangles\)"),
    Case("binary_off_cgal_layout", [TOOL, "info", f"{DATA}/binary_tetrahedron_cgal_layout.off"],
         0, stdout=r"vertices: 4\nedges: 6\nfaces: 4 \(all triangles\)"),
    refused_by_info("binary_off_huge_face_message", "binary_off_huge_face.off",
                    r"the vertex count of face 0 \(2000000000\) is more than the rest of the file can hold"),
    refused_by_info("ply_huge_list_message", "binary_ply_huge_list.ply",
                    r"a list size \(2000000000\) is more than the rest of the file can hold"),
    # Found by the fuzzer: CGAL's reader adds such a property to the last element of an empty list.
    refused_by_info("ply_property_before_element_message", "ply_property_before_element.ply",
                    r"\(PLY\): a property line comes before any element line"),
    refused_by_info("ply_uchar_coordinate_message", "ply_uchar_coordinate.ply",
                    r'\(PLY\): the vertex property "x" is of type uchar. CGAL.s reader takes float or double '
                    r"coordinates"),
    refused_by_info("ply_negative_count_message", "ply_negative_count.ply",
                    r'\(PLY\): the count of the element "vertex" is not a whole number \("-1"\)'),
    refused_by_info("ply_no_z_message", "ply_no_z.ply",
                    r'\(PLY\): the vertex element has no property "z"'),
    refused_by_info("ply_truncated_face_message", "ply_truncated_face.ply",
                    r"\(PLY\): the file ends before face 3 \(truncated\)"),
    refused_by_info("ply_fractional_index_message", "ply_fractional_index.ply",
                    r'\(PLY\): line [0-9]+: the property "vertex_indices" of face 3 is "2.5", not a whole number'),
    refused_by_info("ply_nan_message", "binary_ply_nan.ply",
                    r"vertex 3 has a non-finite coordinate"),
    Case("directory_as_mesh", [TOOL, "info", DATA], 2, stderr=r"it is a directory, not a mesh file"),
    Case("non_manifold_message", [TOOL, "signatures", f"{BAD}/non_manifold_edge.off"],
         2, stderr=r"do not form a manifold surface: edge \(0, 1\) is shared by 3 faces: faces 0, 1 and 2, on lines "
                   r"8, 9 and 10;"),
    Case("non_manifold_vertex_message", [TOOL, "signatures", f"{BAD}/non_manifold_vertex.off"],
         2, stderr=r"vertex 0 is where separate sheets meet: no edge around it joins faces 0 and 1, on lines 8 and 9;"),
    Case("non_orientable_message", [TOOL, "signatures", f"{BAD}/non_orientable.off"],
         2, stderr=r"the faces cannot be oriented consistently"),
    Case("vertex_twice_message", [TOOL, "signatures", f"{BAD}/vertex_twice.off"],
         2, stderr=r"face 1 \(line 8\) uses a vertex twice"),
    Case("obj_non_manifold_message", [TOOL, "signatures", f"{BAD}/obj_non_manifold_edge.obj"],
         2, stderr=r"edge \(0, 1\) is shared by 3 faces: faces 0, 1 and 2, on lines 7, 8 and 10;"),
    Case("short_face_message", [TOOL, "signatures", f"{BAD}/two_vertex_face.off"],
         2, stderr=r"face 0 has fewer than 3 vertices"),
    # OBJ, read by toposig's own reader: the tetrahedron written with a byte order
    # mark, texture and normal indices, a tab, negative indices, a continued line,
    # groups, a line element and "fo" gives the diagrams of the same OFF mesh; bad
    # indices are named.
    Case("obj_reads_as_off", [TOOL, "diagrams", f"{DATA}/tetrahedron.obj"], 0, stdout_to="obj_d.txt",
         setup=[tool("diagrams", TETRA_OUTWARD, stdout_to="off_d.txt")], then=[same_files("obj_d.txt", "off_d.txt")]),
    Case("one_vertex_mesh", [TOOL, "signatures", f"{DATA}/one_vertex.off"], 2, stderr=r"has no edges \(a point set\)"),
    # Vertices of valence 100,000 (a bicone's apexes; a fan's centre on the boundary):
    # the mesh is built with its halfedges linked as CGAL's add_face links them.
    Case("high_valence_bicone", [TOOL, "info", f"{OUT}/bicone.off"], 0,
         setup=[script("make_fan.py", "bicone", "100000", f"{OUT}/bicone.off")],
         stdout=r"^mesh: .*\nvertices: 100002\nedges: 300000\nfaces: 200000 \(all triangles\)\n"
                r"connected components: 1\nboundary loops: 0\nEuler characteristic: 2\ngenus: 0\n"),
    Case("high_valence_fan", [TOOL, "info", f"{OUT}/fan.off"], 0,
         setup=[script("make_fan.py", "fan", "100000", f"{OUT}/fan.off")],
         stdout=r"\nvertices: 100001\nedges: 199999\nfaces: 99999 \(all triangles\)\nconnected components: 1\n"
                r"boundary loops: 1\n(.*\n)*  component 0: 100001 vertices, 199999 edges, 99999 faces, b = 1, chi = 1, "
                r"genus 0\n"),
]
# Every file of the hostile corpus: a clear message and a failure (with the exact backend, so
# that the zero-area face is refused too).
CASES += [Case("bad_file_" + name, [TOOL, "signatures", f"{BAD}/{file}", "--distance", "exact"],
               REFUSED_BY_EXACT.get(name, 2),
               stderr=r"toposig signatures: .*(cannot read|non-finite|empty|zero area)")
          for name, file in BAD_FILES.items()]
