# The command line: its outputs, and a clear message with a non-zero exit on
# every error path.  Each test: expect.sh success|failure REGEX COMMAND...
set(EXPECT ${CMAKE_CURRENT_SOURCE_DIR}/expect.sh)
set(BAD ${TOPOSIG_TEST_DATA}/bad)
set(TOOL $<TARGET_FILE:toposig>)

function(cli_test name want regex)
  add_test(NAME cli_${name} COMMAND bash ${EXPECT} ${want} ${regex} ${ARGN})
  set_tests_properties(cli_${name} PROPERTIES TIMEOUT 120)
endfunction()

cli_test(help success "commands:" ${TOOL} --help)
cli_test(no_command failure "usage: toposig" ${TOOL})
cli_test(signatures_help success "usage: toposig signatures" ${TOOL} signatures --help)
cli_test(diagrams_help success "usage: toposig diagrams" ${TOOL} diagrams -h)
cli_test(default_mesh success "^vertex,s0,s1,s2,s3,s4,s5,s6,s7,s8,s9\\n0,[0-9.e-]+(,[0-9.e-]+){9}\\n5,"
         ${TOOL} signatures --vertices 0,5)
cli_test(options success "^vertex,s0,s1,s2\\n3,[0-9.]+,[0-9.e-]+,[0-9.e-]+\\n$"
         ${TOOL} signatures ${TOPOSIG_TEST_DATA}/knot.off --vertices 3 --dim 3 --ecc --no-log)
cli_test(diagrams_default success "^(0 [0-9.e-]+ [0-9.e-]+\\n)+0 [0-9.e-]+ inf\\n$" ${TOOL} diagrams --vertices 0)
cli_test(output_file success "^vertex,s0,s1,s2,s3,s4,s5,s6,s7,s8,s9\\n1,.*\\n2,.*\\n3,.*\\n$"
         bash -c "$<TARGET_FILE:toposig> signatures --vertices 1-3 -o ${CMAKE_CURRENT_BINARY_DIR}/out.csv && cat ${CMAKE_CURRENT_BINARY_DIR}/out.csv")
cli_test(exact_backend success "^(0 [0-9.e-]+ [0-9.e-]+\\n)*0 [0-9.e-]+ inf\\n$" ${TOOL} diagrams ${TOPOSIG_TEST_DATA}/sphere.off --vertices 0 --distance exact)
cli_test(heat_backend success "^(0 [0-9.e-]+ [0-9.e-]+\\n)*0 [0-9.e-]+ inf\\n$" ${TOOL} diagrams ${TOPOSIG_TEST_DATA}/sphere.off --vertices 0 --distance heat)
cli_test(quads_dijkstra success "inf" ${TOOL} diagrams ${TOPOSIG_TEST_DATA}/torus_quad.off --vertices 0)

# (--quiet: progress lines on standard error would mix with the output checked.)
cli_test(threads_byte_identical success "^identical\\n$"
         bash -c "$<TARGET_FILE:toposig> signatures ${TOPOSIG_TEST_DATA}/elephant.off --threads 1 --quiet -o ${CMAKE_CURRENT_BINARY_DIR}/t1.csv && $<TARGET_FILE:toposig> signatures ${TOPOSIG_TEST_DATA}/elephant.off --threads 2 --quiet -o ${CMAKE_CURRENT_BINARY_DIR}/t2.csv && cmp ${CMAKE_CURRENT_BINARY_DIR}/t1.csv ${CMAKE_CURRENT_BINARY_DIR}/t2.csv && echo identical")
cli_test(boost_dijkstra_same_output success "^identical\\n$"
         bash -c "$<TARGET_FILE:toposig> diagrams --vertices 0-99 -o ${CMAKE_CURRENT_BINARY_DIR}/d1.txt && $<TARGET_FILE:toposig> diagrams --vertices 0-99 --distance boost-dijkstra -o ${CMAKE_CURRENT_BINARY_DIR}/d2.txt && cmp ${CMAKE_CURRENT_BINARY_DIR}/d1.txt ${CMAKE_CURRENT_BINARY_DIR}/d2.txt && echo identical")
cli_test(bad_threads failure "--threads must be between 0" ${TOOL} signatures --threads -3)
set(DIAGRAMS ${TOPOSIG_TEST_DATA}/diagrams)
cli_test(bottleneck_known success "^1\\n$" ${TOOL} bottleneck ${DIAGRAMS}/a.txt ${DIAGRAMS}/b.txt)
cli_test(bottleneck_of_diagrams_output success "^0\\n$"
         bash -c "$<TARGET_FILE:toposig> diagrams --vertices 7 -o ${CMAKE_CURRENT_BINARY_DIR}/v7.txt && $<TARGET_FILE:toposig> bottleneck ${CMAKE_CURRENT_BINARY_DIR}/v7.txt ${CMAKE_CURRENT_BINARY_DIR}/v7.txt")
cli_test(bottleneck_essential_counts success "^inf\\n$" ${TOOL} bottleneck ${DIAGRAMS}/a.txt ${DIAGRAMS}/finite_only.txt)
cli_test(bottleneck_below_diagonal failure "line 2: death < birth" ${TOOL} bottleneck ${DIAGRAMS}/a.txt ${DIAGRAMS}/below_diagonal.txt)
cli_test(bottleneck_two_vertices failure "several base vertices" ${TOOL} bottleneck ${DIAGRAMS}/two_vertices.txt ${DIAGRAMS}/a.txt)
cli_test(bottleneck_not_a_number failure "line 1: not a number" ${TOOL} bottleneck ${DIAGRAMS}/not_a_number.txt ${DIAGRAMS}/a.txt)
cli_test(bottleneck_one_file failure "two diagram files" ${TOOL} bottleneck ${DIAGRAMS}/a.txt)
cli_test(stability_noise success "Theorem 3.2 .*\\n.*\\nboth ratios <= 1"
         ${TOOL} stability ${TOPOSIG_TEST_DATA}/knot.off --noise 0.1 --vertices 0-199)
cli_test(stability_second_mesh success "both ratios <= 1"
         ${TOOL} stability ${TOPOSIG_TEST_DATA}/knot.off --second ${TOPOSIG_TEST_DATA}/knot.off --vertices 0-9)
cli_test(stability_bad_noise failure "--noise must be a finite number >= 0" ${TOOL} stability --noise -1)
cli_test(stability_map_without_second failure "--map needs --second" ${TOOL} stability --map x.txt)
cli_test(diagrams_npy success "^npy ok\\n$"
         bash -c "rm -f ${CMAKE_CURRENT_BINARY_DIR}/dn_*.npy && $<TARGET_FILE:toposig> diagrams --vertices 3,8 --npy ${CMAKE_CURRENT_BINARY_DIR}/dn_ && $<TARGET_FILE:toposig> diagrams --vertices 3,8 -o ${CMAKE_CURRENT_BINARY_DIR}/dn.txt && /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_diagram_npy.py ${CMAKE_CURRENT_BINARY_DIR}/dn.txt ${CMAKE_CURRENT_BINARY_DIR}/dn_ 3 8")
cli_test(diagrams_npy_empty_prefix failure "option --npy has an empty value" ${TOOL} diagrams --vertices 0 --npy=)
# A file of the set that cannot be written (here a directory in its place)
# removes those written before it.
cli_test(diagrams_npy_failure_leaves_no_partial_set success "dnp/q_8.npy: it is a directory\\nno partial set\\n$"
         bash -c "d=${CMAKE_CURRENT_BINARY_DIR}/dnp && rm -rf $d && mkdir -p $d/q_8.npy && ($<TARGET_FILE:toposig> diagrams --vertices 3,8 --npy $d/q_ --quiet 2>&1 && echo wrote || (test -e $d/q_3.npy && echo partial || echo no partial set))")
cli_test(unknown_command failure "unknown command" ${TOOL} frobnicate)
cli_test(unknown_option failure "unknown option --frob" ${TOOL} signatures --frob)
cli_test(missing_value failure "needs a value" ${TOOL} signatures --dim)
cli_test(missing_file failure "cannot open mesh file .*no_such.off" ${TOOL} signatures no_such.off)
cli_test(bad_extension failure "unknown mesh format" ${TOOL} signatures ${CMAKE_CURRENT_SOURCE_DIR}/expect.sh)
cli_test(bad_index failure "vertex index 5000 is out of range .*1197 vertices" ${TOOL} signatures --vertices 5000)
cli_test(bad_index_text failure "whole number" ${TOOL} signatures --vertices 1,x)
cli_test(bad_range failure "increasing range" ${TOOL} signatures --vertices 5-2)
cli_test(bad_dim failure "--dim must be between 1" ${TOOL} signatures --dim 0)
cli_test(bad_dim_text failure "--dim must be a whole number" ${TOOL} signatures --dim ten)
cli_test(bad_distance failure "dijkstra, exact, heat or boost-dijkstra" ${TOOL} signatures --distance geodesic)
cli_test(two_meshes failure "more than one mesh" ${TOOL} signatures a.off b.off)
cli_test(quads_exact failure "triangle mesh" ${TOOL} signatures ${TOPOSIG_TEST_DATA}/torus_quad.off --distance exact)
cli_test(quads_heat failure "triangle mesh" ${TOOL} signatures ${TOPOSIG_TEST_DATA}/torus_quad.off --distance heat)
cli_test(unwritable_output failure "cannot write" ${TOOL} signatures --vertices 0 -o /nonexistent/folder/out.csv)

# toposig info: genus of closed connected meshes, and the per-component report
# when the genus of the whole is not defined.
cli_test(info_help success "usage: toposig info" ${TOOL} info --help)
cli_test(info_genus_0_sphere success "\\nconnected components: 1\\nboundary loops: 0\\nEuler characteristic: 2\\ngenus: 0\\n"
         ${TOOL} info ${TOPOSIG_TEST_DATA}/sphere.off)
# What info foresees is what the backends do: heat refuses an isolated vertex.
cli_test(info_isolated_vertex success "\\n  isolated vertices: as base vertices they see no other vertex. heat refuses the mesh"
         ${TOOL} info ${TOPOSIG_TEST_DATA}/tetrahedron_isolated_vertex.off)
cli_test(signatures_heat_isolated_vertex failure "needs every vertex on a face, and vertex 4 is isolated"
         ${TOOL} signatures ${TOPOSIG_TEST_DATA}/tetrahedron_isolated_vertex.off --distance heat)
cli_test(info_genus_1_knot success "\\nboundary loops: 0\\nEuler characteristic: 0\\ngenus: 1\\n" ${TOOL} info ${TOPOSIG_TEST_DATA}/knot.off)
cli_test(info_genus_2_femur success "\\nboundary loops: 0\\nEuler characteristic: -2\\ngenus: 2\\n" ${TOOL} info ${TOPOSIG_TEST_DATA}/femur.off)
cli_test(info_genus_3_elephant success "\\nboundary loops: 0\\nEuler characteristic: -4\\ngenus: 3\\n"
         ${TOOL} info ${TOPOSIG_TEST_DATA}/elephant.off)
cli_test(info_quads success "^mesh: .*\\nvertices: 25\\nedges: 50\\nfaces: 25 \\(25 not triangles, up to 4 sides\\)\\n(.*\\n)*genus: 1\\n(.*\\n)*  polygonal faces: dijkstra and boost-dijkstra ok, exact and heat refuse"
         ${TOOL} info ${TOPOSIG_TEST_DATA}/torus_quad.off)
cli_test(info_boundary success "\\nboundary loops: 1\\nEuler characteristic: 1\\ngenus: not defined for the mesh as a whole \\(boundary present\\).*\\n  component 0: 548 vertices, 1561 edges, 1014 faces, b = 1, chi = 1, genus 0\\n(.*\\n)*  boundary: "
         ${TOOL} info ${TOPOSIG_TEST_DATA}/mesh_with_border.off)
cli_test(info_default_mesh success "hand.off\\nvertices: 1197\\n" ${TOOL} info)
cli_test(info_two_meshes failure "more than one mesh" ${TOOL} info a.off b.off)

# signatures --format npy|ply: the same values as the CSV of the same run.
set(CHECK_ARRAYS "/usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_arrays.py")
set(OUT ${CMAKE_CURRENT_BINARY_DIR})
cli_test(signatures_npy success "^consistent\\n$"
         bash -c "$<TARGET_FILE:toposig> signatures --vertices 0,5,7 -o ${OUT}/s.csv && $<TARGET_FILE:toposig> signatures --vertices 0,5,7 -o ${OUT}/s.npy && ${CHECK_ARRAYS} npy ${OUT}/s.npy ${OUT}/s.csv 3 10 ${OUT}/s.npy.vertices.txt")
cli_test(signatures_ply success "^consistent\\n$"
         bash -c "$<TARGET_FILE:toposig> signatures --vertices 0,5,7 -o ${OUT}/p.csv && $<TARGET_FILE:toposig> signatures --vertices 0,5,7 --format ply --color-by 3 -o ${OUT}/p.out && ${CHECK_ARRAYS} ply ${OUT}/p.out ${OUT}/p.csv 1197")
cli_test(signatures_ply_reads_back success "\\nvertices: 1197\\nedges: 3585\\nfaces: 2390 \\(all triangles\\)\\n(.*\\n)*genus: 0\\n"
         bash -c "$<TARGET_FILE:toposig> signatures --vertices 0-9 --dim 3 -o ${OUT}/r.ply && $<TARGET_FILE:toposig> info ${OUT}/r.ply")
cli_test(signatures_ball_radius success "^consistent\\n$"
         bash -c "$<TARGET_FILE:toposig> diagrams --vertices 0-39 -o ${OUT}/b.txt && $<TARGET_FILE:toposig> signatures --vertices 0-39 --no-log --ecc --dim 8 --ball-radius 0.9 -o ${OUT}/b.csv && /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_ball_signatures.py ${OUT}/b.txt ${OUT}/b.csv 0.9")
cli_test(signatures_relative_ball_radius success "^consistent\\n$"
         bash -c "$<TARGET_FILE:toposig> diagrams --vertices 0-39 -o ${OUT}/rb.txt && $<TARGET_FILE:toposig> signatures --vertices 0-39 --no-log --ecc --dim 8 --relative-ball-radius 0.3 -o ${OUT}/rb.csv && /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_ball_signatures.py ${OUT}/rb.txt ${OUT}/rb.csv 0.3 relative")
cli_test(signatures_relative_and_absolute_radius failure "--ball-radius and --relative-ball-radius both given: use one"
         ${TOOL} signatures --vertices 0 --ball-radius 1 --relative-ball-radius 0.3)
cli_test(signatures_relative_ball_radius_negative failure "--relative-ball-radius must be a finite number >= 0, not \"-0.3\""
         ${TOOL} signatures --vertices 0 --relative-ball-radius -0.3)
cli_test(signatures_ball_radius_nan failure "--ball-radius must be a finite number >= 0, not \"nan\""
         ${TOOL} signatures --vertices 0 --ball-radius nan)
cli_test(signatures_npy_stdout failure "--format npy is binary and needs -o FILE" ${TOOL} signatures --vertices 0 --format npy)
cli_test(signatures_bad_format failure "--format must be csv, npy or ply" ${TOOL} signatures --format xml)
cli_test(signatures_color_by_range failure "--color-by 99 is out of range: the signatures have 10 components"
         ${TOOL} signatures --vertices 0 --color-by 99 -o ${OUT}/never.ply)
cli_test(signatures_color_by_not_ply failure "--color-by applies to --format ply only" ${TOOL} signatures --vertices 0 --color-by 1)

# --vertices-file: the same base vertices as --vertices.
cli_test(vertices_file success "^identical\\n$"
         bash -c "printf '# base vertices\\n3\\n\\n 7  # the tip\\n12\\n' > ${OUT}/v.txt && $<TARGET_FILE:toposig> signatures --vertices-file ${OUT}/v.txt -o ${OUT}/vf.csv && $<TARGET_FILE:toposig> signatures --vertices 3,7,12 -o ${OUT}/vl.csv && cmp ${OUT}/vf.csv ${OUT}/vl.csv && echo identical")
cli_test(vertices_file_bad_index failure "line 2: vertex index 9999 is out of range"
         bash -c "printf '3\\n9999\\n' > ${OUT}/vb.txt && $<TARGET_FILE:toposig> diagrams --vertices-file ${OUT}/vb.txt")
cli_test(vertices_file_missing failure "cannot open vertex file" ${TOOL} signatures --vertices-file ${OUT}/no_such.txt)
cli_test(vertices_and_file failure "--vertices and --vertices-file both given" ${TOOL} signatures --vertices 1 --vertices-file x.txt)

# Every file of the hostile corpus: a clear message and a non-zero exit (with the
# exact backend, so that the zero-area face is refused too).
file(GLOB bad_files ${BAD}/*)
foreach(bad ${bad_files})
  get_filename_component(bad_name ${bad} NAME_WE)
  cli_test(bad_file_${bad_name} failure "toposig signatures: .*(cannot read|non-finite|empty|zero area)"
           ${TOOL} signatures ${bad} --distance exact)
endforeach()
# The messages of the corpus files that name a scale or a count.
cli_test(huge_coordinate_message failure "huge_coordinate.off: vertex 1 has coordinate 1e\\+120, beyond 1e100 in magnitude: rescale"
         ${TOOL} info ${BAD}/huge_coordinate.off)
cli_test(tiny_extent_message failure "tiny_extent.off: the mesh spans 1e-200, below 1e-100"
         ${TOOL} info ${BAD}/tiny_extent.off)
cli_test(extra_faces_message failure "extra_faces.off, line 7: more data after the 1 face the header announces"
         ${TOOL} info ${BAD}/extra_faces.off)
cli_test(ply_negative_index_message failure "face 0 uses vertex -1 \\(negative\\), but the mesh has 3 vertices"
         ${TOOL} info ${BAD}/ply_negative_index.ply)
# ASCII PLY: a value too many on an element's line is named there (CGAL's reader,
# which reads words, would shift every value after it).
cli_test(ply_extra_face_value_message failure "ply_extra_face_value.ply \\(PLY\\): line 14: face 0 has more values than its 1 property \\(one element per line"
         ${TOOL} info ${BAD}/ply_extra_face_value.ply)
cli_test(ply_extra_vertex_value_message failure "ply_extra_vertex_value.ply \\(PLY\\): line 10: vertex 0 has more values than its 3 properties"
         ${TOOL} info ${BAD}/ply_extra_vertex_value.ply)
cli_test(ply_data_after_elements_message failure "ply_data_after_elements.ply \\(PLY\\): line 18: data after the elements the header announces \\(wrong counts"
         ${TOOL} info ${BAD}/ply_data_after_elements.ply)
cli_test(binary_ply_face_count_too_small_message failure "binary_ply_face_count_too_small.ply \\(PLY\\): 13 bytes after the elements the header announces \\(a count too small"
         ${TOOL} info ${BAD}/binary_ply_face_count_too_small.ply)
# Binary STL: the size must be that of the triangles the header announces.
cli_test(stl_zero_count_message failure "stl_zero_count.stl \\(binary STL\\): its header announces 0 triangles, 84 bytes, and the file has 284 \\(a wrong count"
         ${TOOL} info ${BAD}/stl_zero_count.stl)
cli_test(stl_truncated_message failure "stl_truncated.stl \\(binary STL\\): its header announces 4 triangles, 284 bytes, and the file has 254 \\(truncated\\)"
         ${TOOL} info ${BAD}/stl_truncated.stl)
cli_test(stl_solid_header_wrong_count_message failure "stl_solid_header_wrong_count.stl \\(binary STL\\): its header announces 3 triangles, 234 bytes, and the file has 284"
         ${TOOL} info ${BAD}/stl_solid_header_wrong_count.stl)
cli_test(stl_neither_message failure "stl_neither_ascii_nor_binary.stl: neither an ASCII STL \\(text that starts with \"solid\"\\) nor a binary STL"
         ${TOOL} info ${BAD}/stl_neither_ascii_nor_binary.stl)
# An ASCII STL after a blank line (CGAL's reader skips leading white space).
cli_test(stl_ascii success "faces: 4 \\(all triangles\\)\\nconnected components: 1\\nboundary loops: 0\\n"
         ${TOOL} info ${TOPOSIG_TEST_DATA}/tetrahedron_ascii.stl)
cli_test(ply_missing_value_message failure "ply_missing_value.ply \\(PLY\\): line 10: vertex 0 ends before its property \"z\""
         ${TOOL} info ${BAD}/ply_missing_value.ply)
cli_test(ply_float_overflow_message failure "ply_float_overflow.ply \\(PLY\\): line 11: the property \"x\" of vertex 1 is \"1e39\", out of the range of float"
         ${TOOL} info ${BAD}/ply_float_overflow.ply)
# OBJ, read by toposig's own reader: the tetrahedron written with a byte order
# mark, texture and normal indices, a tab, negative indices, a continued line,
# groups, a line element and "fo" gives the diagrams of the same OFF mesh; bad
# indices are named.
cli_test(obj_reads_as_off success "^identical\\n$"
         bash -c "$<TARGET_FILE:toposig> diagrams ${TOPOSIG_TEST_DATA}/tetrahedron.obj > ${OUT}/obj_d.txt && $<TARGET_FILE:toposig> diagrams ${TOPOSIG_TEST_DATA}/tetrahedron_outward.off > ${OUT}/off_d.txt && cmp ${OUT}/obj_d.txt ${OUT}/off_d.txt && echo identical")
cli_test(obj_zero_index_message failure "obj_zero_index.obj, line 5: face 0 uses vertex 0: OBJ indices start at 1"
         ${TOOL} info ${BAD}/obj_zero_index.obj)
cli_test(obj_huge_index_message failure "obj_huge_index.obj, line 6: face 1 uses vertex 99999999999, but the file has 4 vertices\\n"
         ${TOOL} info ${BAD}/obj_huge_index.obj)
cli_test(obj_fractional_index_message failure "obj_fractional_index.obj, line 6: face 1: \"1.5\" is not a vertex index"
         ${TOOL} info ${BAD}/obj_fractional_index.obj)
cli_test(obj_index_out_of_range_message failure "obj_index_out_of_range.obj, line 8: a face uses vertex 5, but the file has 4 vertices"
         ${TOOL} info ${BAD}/obj_index_out_of_range.obj)
cli_test(obj_negative_index_message failure "obj_negative_index.obj, line 4: face 0 uses vertex -4, but the file has 3 vertices before it"
         ${TOOL} info ${BAD}/obj_negative_index.obj)
cli_test(obj_short_vertex_message failure "obj_short_vertex.obj, line 3: vertex 2 has fewer than 3 coordinates"
         ${TOOL} info ${BAD}/obj_short_vertex.obj)
cli_test(obj_carriage_returns_message failure "obj_carriage_returns.obj, line 1: a carriage return inside the line: are the line ends CR alone"
         ${TOOL} info ${BAD}/obj_carriage_returns.obj)
cli_test(obj_nul_in_number_message failure "obj_nul_in_number.obj, line 2: binary data where text was expected \\(byte 0x00 at column 4\\)"
         ${TOOL} info ${BAD}/obj_nul_in_number.obj)
# A binary file named .off is said to be binary, not taken for CR line ends;
# a word of a file is quoted at most 40 bytes long.
cli_test(off_binary_data_message failure "garbage.off, line 1: binary data where text was expected \\(byte 0x1f at column 9\\)"
         ${TOOL} info ${BAD}/garbage.off)
cli_test(off_long_word_message failure "long_word.off, line 3: vertex 0: \"x{40}...\" is not a number\\n$"
         ${TOOL} info ${BAD}/long_word.off)
cli_test(signatures_vertices_trailing_comma failure "--vertices: \"1,\" has an empty item \\(a comma too many\\?\\)"
         ${TOOL} signatures --vertices 1,)
cli_test(bottleneck_overflow failure "overflow.txt, line 1: a value beyond the range of a double: \"1e400 1e401\""
         ${TOOL} bottleneck ${DIAGRAMS}/a.txt ${DIAGRAMS}/overflow.txt)
cli_test(obj_call_message failure "obj_call.obj, line 1: \"call\" \\(the statements of another file\\) is not supported"
         ${TOOL} info ${BAD}/obj_call.obj)
cli_test(obj_unknown_statement_message failure "obj_unknown_statement.obj, line 5: unknown statement \"foo\""
         ${TOOL} info ${BAD}/obj_unknown_statement.obj)
# A mesh of edges 1e80 long: Dijkstra's distances scale with it (sqrt(2) 1e80);
# the exact and heat backends, which raise lengths to the fourth power, refuse it
# (they answered 0 and DBL_MAX), and info says so beforehand.
set(LARGE ${TOPOSIG_TEST_DATA}/large_tetrahedron.off)
cli_test(large_scale_dijkstra success "^1 1.4142135623730951e\\+80 inf\\n$" ${TOOL} diagrams ${LARGE} --vertices 1)
cli_test(large_scale_exact failure "the exact geodesic backend needs edge lengths between 1e-60 and 1e60"
         ${TOOL} diagrams ${LARGE} --vertices 1 --distance exact)
cli_test(large_scale_heat failure "the heat method backend needs edge lengths between 1e-60 and 1e60"
         ${TOOL} diagrams ${LARGE} --vertices 1 --distance heat)
cli_test(large_scale_info success "edge lengths outside \\[1e-60, 1e60\\]: dijkstra and boost-dijkstra ok, exact and heat refuse"
         ${TOOL} info ${LARGE})
cli_test(info_empty_mesh success "boundary loops: 0\\nEuler characteristic: 0\\ngenus: not defined \\(empty mesh\\)\\n"
         ${TOOL} info ${TOPOSIG_TEST_DATA}/empty_mesh.off)
cli_test(empty_option_value failure "option -o has an empty value"
         bash -c "$<TARGET_FILE:toposig> features ${TOPOSIG_TEST_DATA}/tetrahedron.off -o ''")
cli_test(features_output_folder_checked_first failure "cannot write ${OUT}/no_such_folder/f.npy: its folder ${OUT}/no_such_folder does not exist\\n$"
         ${TOOL} features ${TOPOSIG_TEST_DATA}/tetrahedron.off -o ${OUT}/no_such_folder/f.npy)
cli_test(signatures_npy_removes_stale_vertex_list success "^gone\\n$"
         bash -c "$<TARGET_FILE:toposig> signatures ${TOPOSIG_TEST_DATA}/tetrahedron.off --vertices 0 --format npy -o ${OUT}/stale.npy --quiet && test -f ${OUT}/stale.npy.vertices.txt && $<TARGET_FILE:toposig> signatures ${TOPOSIG_TEST_DATA}/tetrahedron.off --format npy -o ${OUT}/stale.npy --quiet && (test -e ${OUT}/stale.npy.vertices.txt || echo gone)")
cli_test(bottleneck_value_too_large failure "huge_value.txt, line 1: a value beyond 1e150 in magnitude"
         ${TOOL} bottleneck ${DIAGRAMS}/a.txt ${DIAGRAMS}/huge_value.txt)
cli_test(bottleneck_directory failure "cannot open diagram file ${TOPOSIG_TEST_DATA}/diagrams: it is a directory"
         ${TOOL} bottleneck ${DIAGRAMS}/a.txt ${TOPOSIG_TEST_DATA}/diagrams)
cli_test(label_model_directory failure "cannot open model file ${TOPOSIG_TEST_DATA}: it is a directory"
         ${TOOL} label ${TOPOSIG_TEST_DATA} ${TOPOSIG_TEST_DATA}/tetrahedron.off --output x.lab)
cli_test(bottleneck_hexadecimal failure "hexadecimal.txt, line 1: not a number: \"0x10 0x20\""
         ${TOOL} bottleneck ${DIAGRAMS}/a.txt ${DIAGRAMS}/hexadecimal.txt)

# Binary OFF, in Geomview's layout (a colour count after each face) and in the one CGAL's reader expects.
cli_test(binary_off success "vertices: 4\\nedges: 6\\nfaces: 4 \\(all triangles\\)" ${TOOL} info ${TOPOSIG_TEST_DATA}/binary_tetrahedron.off)
cli_test(binary_off_cgal_layout success "vertices: 4\\nedges: 6\\nfaces: 4 \\(all triangles\\)"
         ${TOOL} info ${TOPOSIG_TEST_DATA}/binary_tetrahedron_cgal_layout.off)
cli_test(binary_off_huge_face_message failure "the vertex count of face 0 \\(2000000000\\) is more than the rest of the file can hold"
         ${TOOL} info ${BAD}/binary_off_huge_face.off)
cli_test(ply_huge_list_message failure "a list size \\(2000000000\\) is more than the rest of the file can hold"
         ${TOOL} info ${BAD}/binary_ply_huge_list.ply)
# Found by the fuzzer: CGAL's reader adds such a property to the last element of an empty list.
cli_test(ply_property_before_element_message failure "\\(PLY\\): a property line comes before any element line"
         ${TOOL} info ${BAD}/ply_property_before_element.ply)
cli_test(ply_uchar_coordinate_message failure "\\(PLY\\): the vertex property \"x\" is of type uchar. CGAL.s reader takes float or double coordinates"
         ${TOOL} info ${BAD}/ply_uchar_coordinate.ply)
cli_test(ply_negative_count_message failure "\\(PLY\\): the count of the element \"vertex\" is not a whole number \\(\"-1\"\\)"
         ${TOOL} info ${BAD}/ply_negative_count.ply)
cli_test(ply_no_z_message failure "\\(PLY\\): the vertex element has no property \"z\"" ${TOOL} info ${BAD}/ply_no_z.ply)
cli_test(ply_truncated_face_message failure "\\(PLY\\): the file ends before face 3 \\(truncated\\)"
         ${TOOL} info ${BAD}/ply_truncated_face.ply)
cli_test(ply_fractional_index_message failure "\\(PLY\\): line [0-9]+: the property \"vertex_indices\" of face 3 is \"2.5\", not a whole number"
         ${TOOL} info ${BAD}/ply_fractional_index.ply)
cli_test(ply_nan_message failure "vertex 3 has a non-finite coordinate" ${TOOL} info ${BAD}/binary_ply_nan.ply)
cli_test(directory_as_mesh failure "it is a directory, not a mesh file" ${TOOL} info ${TOPOSIG_TEST_DATA})
# Standard output and -o: a full disk is an error; a device or a link is written through, never replaced.
if(EXISTS /dev/full)
  cli_test(stdout_full failure "cannot write to standard output" bash -c "$<TARGET_FILE:toposig> info ${TOPOSIG_TEST_DATA}/tetrahedron.off > /dev/full")
endif()
cli_test(output_to_fifo success "^fifo kept\\nvertex,s0"
         bash -c "cd ${OUT} && rm -f out.fifo && mkfifo out.fifo && { cat out.fifo > fifo.csv & } && $<TARGET_FILE:toposig> signatures --vertices 0 -o out.fifo && wait && test -p out.fifo && echo fifo kept && cat fifo.csv")
cli_test(output_through_link success "^link kept\\nvertex,s0[^\\n]*\\n0,[^\\n]*\\nlink kept\\nvertex,s0[^\\n]*\\n0,"
         bash -c "cd ${OUT} && rm -f link_target.csv link.csv && ln -s link_target.csv link.csv && $<TARGET_FILE:toposig> signatures --vertices 0 -o link.csv && test -L link.csv && echo link kept && cat link_target.csv && $<TARGET_FILE:toposig> signatures --vertices 0 -o link.csv && test -L link.csv && echo link kept && cat link_target.csv")
cli_test(output_to_standard_output_name success "^previous\\nvertex,s0"
         bash -c "cd ${OUT} && echo previous > appended.txt && $<TARGET_FILE:toposig> signatures --vertices 0 -o /dev/stdout >> appended.txt && cat appended.txt")
cli_test(one_vertex_mesh failure "has no edges \\(a point set\\)" ${TOOL} signatures ${TOPOSIG_TEST_DATA}/one_vertex.off)
cli_test(non_manifold_message failure "do not form a manifold surface: edge \\(0, 1\\) is shared by 3 faces: faces 0, 1 and 2, on lines 8, 9 and 10;"
         ${TOOL} signatures ${BAD}/non_manifold_edge.off)
cli_test(non_manifold_vertex_message failure "vertex 0 is where separate sheets meet: no edge around it joins faces 0 and 1, on lines 8 and 9;"
         ${TOOL} signatures ${BAD}/non_manifold_vertex.off)
cli_test(non_orientable_message failure "the faces cannot be oriented consistently"
         ${TOOL} signatures ${BAD}/non_orientable.off)
# Vertices of valence 100,000 (a bicone's apexes; a fan's centre on the boundary):
# the mesh is built with its halfedges linked as CGAL's add_face links them.
cli_test(high_valence_bicone success "^mesh: .*\\nvertices: 100002\\nedges: 300000\\nfaces: 200000 \\(all triangles\\)\\nconnected components: 1\\nboundary loops: 0\\nEuler characteristic: 2\\ngenus: 0\\n"
         bash -c "/usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/make_fan.py bicone 100000 ${OUT}/bicone.off && $<TARGET_FILE:toposig> info ${OUT}/bicone.off")
cli_test(high_valence_fan success "\\nvertices: 100001\\nedges: 199999\\nfaces: 99999 \\(all triangles\\)\\nconnected components: 1\\nboundary loops: 1\\n(.*\\n)*  component 0: 100001 vertices, 199999 edges, 99999 faces, b = 1, chi = 1, genus 0\\n"
         bash -c "/usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/make_fan.py fan 100000 ${OUT}/fan.off && $<TARGET_FILE:toposig> info ${OUT}/fan.off")
cli_test(vertex_twice_message failure "face 1 \\(line 8\\) uses a vertex twice" ${TOOL} signatures ${BAD}/vertex_twice.off)
cli_test(obj_non_manifold_message failure "edge \\(0, 1\\) is shared by 3 faces: faces 0, 1 and 2, on lines 7, 8 and 10;"
         ${TOOL} signatures ${BAD}/obj_non_manifold_edge.obj)
cli_test(short_face_message failure "face 0 has fewer than 3 vertices" ${TOOL} signatures ${BAD}/two_vertex_face.off)

# plot-diagram: an SVG with one circle per finite point of the diagram.
cli_test(plot_diagram_svg success "^<\\?xml[^\\n]*\\n<svg [\\s\\S]*\\+inf\\ncircles match\\n$"
         bash -c "$<TARGET_FILE:toposig> plot-diagram --vertex 7 -o ${OUT}/d7.svg && head -c 300 ${OUT}/d7.svg && grep -o '+inf' ${OUT}/d7.svg && test $(grep -c '<circle' ${OUT}/d7.svg) -eq $(($($<TARGET_FILE:toposig> diagrams --vertices 7 | wc -l) - 1)) && echo circles match")
cli_test(plot_diagram_log_heat success "^circles match\\n$"
         bash -c "$<TARGET_FILE:toposig> plot-diagram ${TOPOSIG_TEST_DATA}/sphere.off --vertex 3 --distance heat --log -o ${OUT}/s3.SVG && test $(grep -c '<circle' ${OUT}/s3.SVG) -eq $(($($<TARGET_FILE:toposig> diagrams ${TOPOSIG_TEST_DATA}/sphere.off --vertices 3 --distance heat | wc -l) - 1)) && echo circles match")
find_program(RSVG_CONVERT rsvg-convert)
if(RSVG_CONVERT)
  cli_test(plot_diagram_renders success "^PNG image data, 660 x 620"
           bash -c "$<TARGET_FILE:toposig> plot-diagram --vertex 0 -o ${OUT}/d0.svg && ${RSVG_CONVERT} ${OUT}/d0.svg -o ${OUT}/d0.png && file -b ${OUT}/d0.png")
endif()
cli_test(plot_diagram_no_vertex failure "--vertex I is needed" ${TOOL} plot-diagram -o ${OUT}/never.svg)
cli_test(plot_diagram_bad_vertex failure "--vertex: vertex index 5000 is out of range" ${TOOL} plot-diagram --vertex 5000 -o ${OUT}/never.svg)
cli_test(plot_diagram_not_svg failure "-o .*d.png: the output must be a .svg file" ${TOOL} plot-diagram --vertex 0 -o ${OUT}/d.png)
cli_test(plot_diagram_no_output failure "-o FILE.svg is needed" ${TOOL} plot-diagram --vertex 0)

# render: a PNG of the mesh coloured by a signature component, when toposig is
# built with cairo (the same condition as in src/CMakeLists.txt).
if(TARGET PkgConfig::CAIRO)
  cli_test(render_help success "usage: toposig render" ${TOOL} render --help)
  cli_test(render_png success "^ 89 50 4e 47 0d 0a 1a 0a\\n$"
           bash -c "$<TARGET_FILE:toposig> render -o ${OUT}/hand.png && head -c 8 ${OUT}/hand.png | od -An -tx1")
  # The IHDR width and height (big-endian, bytes 16 to 23): 320 x 240.
  cli_test(render_options success "^ 89 50 4e 47 0d 0a 1a 0a\\n +0 +0 +1 +64 +0 +0 +0 +240\\n$"
           bash -c "$<TARGET_FILE:toposig> render ${TOPOSIG_TEST_DATA}/knot.off --dim 3 --color-by 2 --no-log --view 1,0.5,0 --size 320,240 --edges -o ${OUT}/knot.PNG && head -c 8 ${OUT}/knot.PNG | od -An -tx1 && od -An -tu1 -j16 -N8 ${OUT}/knot.PNG")
  cli_test(render_quads success "^ 89 50 4e 47 0d 0a 1a 0a\\n$"
           bash -c "$<TARGET_FILE:toposig> render ${TOPOSIG_TEST_DATA}/torus_quad.off --edges -o ${OUT}/quads.png && head -c 8 ${OUT}/quads.png | od -An -tx1")
  cli_test(render_not_png failure "-o .*r.svg: the output must be a .png file" ${TOOL} render -o ${OUT}/r.svg)
  cli_test(render_no_output failure "-o FILE.png is needed" ${TOOL} render)
  cli_test(render_color_by_range failure "--color-by 10 is out of range: the signatures have 10 components"
           ${TOOL} render --color-by 10 -o ${OUT}/never.png)
  cli_test(render_zero_view failure "--view must be a nonzero direction, not \"0,0,0\"" ${TOOL} render --view 0,0,0 -o ${OUT}/never.png)
  cli_test(render_bad_view failure "--view takes 3 comma-separated values" ${TOOL} render --view 1,2 -o ${OUT}/never.png)
  cli_test(render_bad_size failure "--size must be between 200 and 8192 pixels" ${TOOL} render --size 600,10 -o ${OUT}/never.png)
else()
  cli_test(render_without_cairo failure "toposig render: error: this toposig was built without cairo" ${TOOL} render -o ${OUT}/never.png)
endif()

# --sample K: farthest-point sampling, deterministic given --seed.
cli_test(sample_rows success "^vertex,s0[^\\n]*\\n([0-9]+,[^\\n]*\\n){5}$" ${TOOL} signatures --sample 5 --seed 3)
cli_test(sample_deterministic success "^same\\nother seed, other vertices\\n$"
         bash -c "$<TARGET_FILE:toposig> signatures --sample 5 --seed 3 -o ${OUT}/fa.csv && $<TARGET_FILE:toposig> signatures --sample 5 --seed 3 -o ${OUT}/fb.csv && cmp ${OUT}/fa.csv ${OUT}/fb.csv && echo same && $<TARGET_FILE:toposig> signatures --sample 5 --seed 4 -o ${OUT}/fc.csv && ! cmp -s ${OUT}/fa.csv.vertices.txt ${OUT}/fc.csv.vertices.txt && echo other seed, other vertices")
cli_test(sample_vertices_file success "^5 ids, as in the rows\\n$"
         bash -c "$<TARGET_FILE:toposig> signatures --sample 5 -o ${OUT}/fs.csv && tail -n +2 ${OUT}/fs.csv | cut -d, -f1 | cmp - ${OUT}/fs.csv.vertices.txt && echo $(wc -l < ${OUT}/fs.csv.vertices.txt) ids, as in the rows")
cli_test(sample_diagrams success "^3 vertices\\n$"
         bash -c "$<TARGET_FILE:toposig> diagrams --sample 3 --seed 1 -o ${OUT}/fd.txt && cut -d' ' -f1 ${OUT}/fd.txt | uniq | cmp - ${OUT}/fd.txt.vertices.txt && echo $(wc -l < ${OUT}/fd.txt.vertices.txt) vertices")
cli_test(sample_too_many failure "--sample 5000 is more than the 1197 vertices of the mesh" ${TOOL} signatures --sample 5000)
cli_test(sample_and_vertices failure "--sample and --vertices or --vertices-file both given" ${TOOL} diagrams --sample 3 --vertices 1)
cli_test(seed_without_sample failure "--seed applies to --sample only" ${TOOL} signatures --seed 3)

# Progress on standard error: plain lines when it is not a terminal, nothing
# with --quiet, never on standard output.
cli_test(progress_plain_lines success "^(toposig signatures: [0-9]+/200 vertices \\([0-9]+ %\\), [0-9]+ vertices/s, [^\\n]* left\\n)+toposig signatures: 200/200 vertices \\(100 %\\), [0-9]+ vertices/s, done in [^\\n]*\\n$"
         bash -c "$<TARGET_FILE:toposig> signatures --vertices 0-199 -o ${OUT}/pg.csv")
cli_test(progress_quiet success "^0 bytes on standard error\\n$"
         bash -c "$<TARGET_FILE:toposig> diagrams --vertices 0-199 --quiet -o ${OUT}/pq.txt 2> ${OUT}/pq.err && echo $(wc -c < ${OUT}/pq.err) bytes on standard error")
cli_test(progress_not_on_stdout success "^201 lines, all results\\n$"
         bash -c "$<TARGET_FILE:toposig> signatures --vertices 0-199 2> /dev/null | grep -c '^[v0-9]' | sed 's/$/ lines, all results/'")
cli_test(progress_same_output success "^identical\\n$"
         bash -c "$<TARGET_FILE:toposig> diagrams --vertices 0-499 --distance heat -o ${OUT}/ph1.txt 2> /dev/null && $<TARGET_FILE:toposig> diagrams --vertices 0-499 --distance heat --quiet -o ${OUT}/ph2.txt && cmp ${OUT}/ph1.txt ${OUT}/ph2.txt && echo identical")

# Ctrl-C: the temporary output file is removed and the exit status is 130.
cli_test(interrupt_removes_temporary success "^1 temporary\\ntoposig: interrupted\\nstatus 130\\n0 left\\n$"
         bash -c "$<TARGET_FILE:toposig> signatures ${TOPOSIG_TEST_DATA}/elephant.off --distance exact --quiet -o ${OUT}/int.csv & p=$! \n sleep 2 \n echo $(ls ${OUT}/int.csv.part* | wc -l) temporary \n kill -INT $p \n wait $p \n echo status $? \n echo $(ls ${OUT}/ | grep -c '^int.csv') left")

# Supervised labeling (train, label, evaluate, features).
set(LABELING ${TOPOSIG_TEST_DATA}/labeling)
set(TETRA ${TOPOSIG_TEST_DATA}/tetrahedron.off)
set(TETRA_OUTWARD ${TOPOSIG_TEST_DATA}/tetrahedron_outward.off)
cli_test(train_help success "usage: toposig train" ${TOOL} train --help)
cli_test(label_help success "usage: toposig label" ${TOOL} label --help)
cli_test(evaluate_help success "usage: toposig evaluate" ${TOOL} evaluate --help)
cli_test(features_help success "usage: toposig features" ${TOOL} features --help)
cli_test(labeling_end_to_end success "accuracy 0\\.9[0-9]* rand_index_error 0\\.[0-9e-]+\\nwithout hks accuracy 0\\.9[0-9]*\\nsegmentations accuracy 0\\.9[0-9]*\\nknn accuracy [0-9.]+\\nboosting accuracy 0\\.9[0-9]*\\nlocal accuracy 0\\.9[0-9]*\\nlocal model checks passed\\n$"
         bash ${CMAKE_CURRENT_SOURCE_DIR}/labeling_end_to_end.sh ${TOOL} ${TOPOSIG_TEST_DATA}/elephant.off
         ${CMAKE_CURRENT_BINARY_DIR}/labeling)
set_tests_properties(cli_labeling_end_to_end PROPERTIES TIMEOUT 300)
cli_test(evaluate_itself success "^faces 4\\nsegments 2\\naccuracy 1\\nrand_index_error 0\\n$"
         ${TOOL} evaluate ${TETRA} ${LABELING}/tetrahedron.labels --truth ${LABELING}/tetrahedron.labels)
cli_test(evaluate_seg success "rand_index_error 0\\nsegmentations 2\\n$"
         ${TOOL} evaluate ${TETRA} ${LABELING}/tetrahedron.labels --seg ${LABELING}/tetrahedron.labels ${LABELING}/tetrahedron.labels)
# A file before --seg is not a segmentation; the accuracy needs triangles.
cli_test(evaluate_stray_argument failure "unexpected argument .*tetrahedron.labels \\(segmentations go after --seg\\)"
         ${TOOL} evaluate ${TETRA} ${LABELING}/tetrahedron.labels ${LABELING}/tetrahedron.labels --seg ${LABELING}/tetrahedron.labels)
cli_test(evaluate_seg_with_value success "rand_index_error 0\\nsegmentations 2\\n$"
         ${TOOL} evaluate ${TETRA} ${LABELING}/tetrahedron.labels --seg=${LABELING}/tetrahedron.labels ${LABELING}/tetrahedron.labels)
cli_test(evaluate_seg_too_short failure "short.seg: 2 segment ids for a mesh of 4 faces \\(one segment id per face"
         bash -c "printf '0\\n1\\n' > ${OUT}/short.seg && $<TARGET_FILE:toposig> evaluate ${TETRA} ${LABELING}/tetrahedron.labels --seg ${OUT}/short.seg")
cli_test(evaluate_seg_empty failure "--seg needs at least one segmentation file"
         ${TOOL} evaluate ${TETRA} ${LABELING}/tetrahedron.labels --seg --truth ${LABELING}/tetrahedron.labels)
cli_test(evaluate_quad_mesh failure "torus_quad.off: evaluate needs a triangle mesh"
         bash -c "seq 25 > ${OUT}/quad.labels && $<TARGET_FILE:toposig> evaluate ${TOPOSIG_TEST_DATA}/torus_quad.off ${OUT}/quad.labels --truth ${OUT}/quad.labels")
# Options a kNN model cannot use are refused before the features are computed.
cli_test(label_knn_no_crf failure "^toposig label: --no-crf is for the forest and xgboost classifiers: a knn model has no probabilities and no CRF\\n$"
         ${TOOL} label ${LABELING}/tetrahedron_knn.model ${TETRA} --output ${OUT}/never.lab --no-crf)
cli_test(features_signature_dim_without_signature failure "--signature-dim and --without-signature both given"
         ${TOOL} features ${TETRA} --without-signature --signature-dim 5 -o ${OUT}/never.npy)
cli_test(feature_names success "^sdf\\nsdf_normalized\\nk1@0.010\\n(.*\\n)*sig_ecc_q\\nsig_0_q\\n(.*\\n)*sig_9_q\\n$" ${TOOL} features --names)
cli_test(feature_names_hks success "(.*\\n)*agd/min\\nhks_0\\n(.*\\n)*hks_7\\nsig_ecc_q\\n" ${TOOL} features --names)
cli_test(feature_names_without_hks success "(.*\\n)*agd/min\\nsig_ecc_q\\n" ${TOOL} features --without-hks --names)
cli_test(feature_names_raw success "(.*\\n)*hks_7\\nsig_ecc\\nsig_0\\n(.*\\n)*sig_9\\n$" ${TOOL} features --signature-values raw --names)
# The default signature columns against their definition, recomputed by numpy
# from the raw ones and the face areas (the other columns must not change).
cli_test(features_signature_quantiles success "^quantiles as defined\\n$"
         bash -c "q=${CMAKE_CURRENT_BINARY_DIR}/quantiles && $<TARGET_FILE:toposig> features ${TOPOSIG_TEST_DATA}/elephant.off --without-hks --cache $q.cache --quiet -o $q.npy && $<TARGET_FILE:toposig> features ${TOPOSIG_TEST_DATA}/elephant.off --without-hks --signature-values raw --cache $q.cache --quiet -o $q.raw.npy && /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_signature_quantiles.py ${TOPOSIG_TEST_DATA}/elephant.off $q.npy $q.raw.npy 11")
# Local signatures: the columns by definition (brute force from toposig
# diagrams), their names, and the refused lists of radii.
# The second features run reads the radius 0.5 from the cache of the first and
# computes 0.25 alone: the check covers the cache and a partial miss.
cli_test(features_local_signatures success "^consistent\\n$"
         bash -c "c=${OUT}/local_cache && rm -rf $c && $<TARGET_FILE:toposig> diagrams ${TOPOSIG_TEST_DATA}/elephant.off --quiet -o ${OUT}/elephant_diagrams.txt && $<TARGET_FILE:toposig> features ${TOPOSIG_TEST_DATA}/elephant.off --without-hks --signature-values raw --signature-radii 0.5 --cache $c --quiet && $<TARGET_FILE:toposig> features ${TOPOSIG_TEST_DATA}/elephant.off --without-hks --signature-values raw --signature-radii 0.25,global,0.5 --cache $c -o ${OUT}/elephant_local.npy 2> ${OUT}/elephant_local.log && grep -q 'local vertex signatures (1 radii)' ${OUT}/elephant_local.log && /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_face_signatures.py ${TOPOSIG_TEST_DATA}/elephant.off ${OUT}/elephant_diagrams.txt ${OUT}/elephant_local.npy 0.25,global,0.5 10")
cli_test(features_local_signature_quantiles success "^quantiles as defined\\n$"
         bash -c "q=${OUT}/local_quantiles && $<TARGET_FILE:toposig> features ${TOPOSIG_TEST_DATA}/elephant.off --without-hks --signature-radii 0.5,global --cache $q.cache --quiet -o $q.npy && $<TARGET_FILE:toposig> features ${TOPOSIG_TEST_DATA}/elephant.off --without-hks --signature-radii 0.5,global --signature-values raw --cache $q.cache --quiet -o $q.raw.npy && /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_signature_quantiles.py ${TOPOSIG_TEST_DATA}/elephant.off $q.npy $q.raw.npy 21")
cli_test(feature_names_local success "(.*\\n)*hks_7\\nsig@0.25_0_q\\n(.*\\n)*sig@0.25_3_q\\nsig_ecc_q\\nsig_0_q\\n(.*\\n)*sig_3_q\\n$"
         ${TOOL} features --signature-radii 0.25,global --signature-dim 4 --names)
cli_test(features_local_radius_twice failure "--signature-radii .*: 0.5 is given twice"
         ${TOOL} features --signature-radii 0.5,global,.5 --names)
cli_test(features_local_radius_zero failure "--signature-radii \\(global, or ball radii in \\(0, 1000\\] .*\\): \"0\" is not global nor a number in that range"
         ${TOOL} features --signature-radii 0 --names)
cli_test(features_local_radius_huge failure "--signature-radii .*: \"1.6e308\" is not global nor a number in that range"
         ${TOOL} features --signature-radii 1.6e308 --names)
cli_test(features_local_radius_blank failure "--signature-radii .*: \" 0.5\" is not global nor a number in that range"
         ${TOOL} features "--signature-radii= 0.5" --names)
cli_test(features_local_radius_empty failure "--signature-radii .*: an empty item in \"0.5,\""
         ${TOOL} features --signature-radii 0.5, --names)
cli_test(features_local_radius_empty_first failure "--signature-radii .*: an empty item in \",0.5\""
         ${TOOL} features --signature-radii ,0.5 --names)
cli_test(features_local_without_signature failure "--signature-radii and --without-signature both given"
         ${TOOL} features --signature-radii 0.5 --without-signature --names)
cli_test(features_bad_signature_values failure "--signature-values must be quantiles or raw, not \"log\""
         ${TOOL} features --signature-values log --names)
cli_test(train_signature_values_without_signature failure "--signature-values and --without-signature both given"
         ${TOOL} train --output x.model --without-signature --signature-values raw ${TETRA} ${LABELING}/tetrahedron.labels)
cli_test(features_hks_degenerate failure "zero_area_face.off: no heat kernel signature \\(.*\\): a degenerate mesh\\? \\(--without-hks leaves it out\\)"
         ${TOOL} features ${BAD}/zero_area_face.off -o ${CMAKE_CURRENT_BINARY_DIR}/never.npy)
cli_test(features_hks_small_mesh success "4 faces, 54 features"
         ${TOOL} features ${TETRA_OUTWARD} -o ${CMAKE_CURRENT_BINARY_DIR}/tetrahedron_features.npy)
# tetrahedron.off has its faces oriented inward: the shape diameter function's
# rays, cast against the normals, meet nothing (CGAL then gives DBL_MAX).
cli_test(features_inward_mesh failure "tetrahedron.off: no ray of the shape diameter function met the mesh: faces oriented inward"
         ${TOOL} features ${TETRA} -o ${CMAKE_CURRENT_BINARY_DIR}/never.npy)
cli_test(evaluate_nothing_to_compare failure "give --truth LABELS or --seg" ${TOOL} evaluate ${TETRA} ${LABELING}/tetrahedron.labels)
cli_test(labels_too_few failure "too_few.labels: 2 labels for a mesh of 4 faces"
         ${TOOL} evaluate ${TETRA} ${LABELING}/too_few.labels --truth ${LABELING}/tetrahedron.labels)
# Control bytes quoted from a file are escaped: a NUL would end the message.
cli_test(labels_control_bytes_escaped failure "nul.labels line 2: \"1\\\\x002\" is not a label \\(a whole number"
         bash -c "printf '0\\n1\\x002\\n0\\n0\\n' > ${OUT}/nul.labels && $<TARGET_FILE:toposig> evaluate ${TETRA} ${OUT}/nul.labels --truth ${LABELING}/tetrahedron.labels")
cli_test(labels_one_label_message failure "one.labels: 1 label for a mesh of 4 faces \\("
         bash -c "echo 0 > ${OUT}/one.labels && $<TARGET_FILE:toposig> evaluate ${TETRA} ${OUT}/one.labels --truth ${LABELING}/tetrahedron.labels")
cli_test(labels_not_a_number failure "not_a_number.labels line 3: \"x\" is not a label \\(a whole number from 0 to"
         ${TOOL} evaluate ${TETRA} ${LABELING}/not_a_number.labels --truth ${LABELING}/tetrahedron.labels)
cli_test(labels_negative failure "line 2: \"-1\" is not a label"
         ${TOOL} train --output ${CMAKE_CURRENT_BINARY_DIR}/never.model ${TETRA} ${LABELING}/negative.labels)
cli_test(train_odd_arguments failure "give pairs of MESH LABELS" ${TOOL} train --output x.model ${TETRA})
cli_test(train_no_output failure "--output MODEL is required" ${TOOL} train ${TETRA} ${LABELING}/tetrahedron.labels)
cli_test(train_output_twice failure "--output and -o both given" ${TOOL} train --output x.model -o y.model ${TETRA} ${LABELING}/tetrahedron.labels)
cli_test(train_bad_classifier failure "--classifier must be forest, xgboost or knn, not \"svm\""
         ${TOOL} train --output x.model --classifier svm ${TETRA} ${LABELING}/tetrahedron.labels)
cli_test(train_bad_knn_metric failure "--knn-metric must be chebyshev or euclidean, not \"manhattan\""
         ${TOOL} train --output x.model --classifier knn --knn-metric manhattan ${TETRA} ${LABELING}/tetrahedron.labels)
cli_test(train_knn_metric_without_knn failure "--knn-metric is for --classifier knn"
         ${TOOL} train --output x.model --knn-metric euclidean ${TETRA} ${LABELING}/tetrahedron.labels)
cli_test(train_knn--rounds failure "--rounds is for --classifier xgboost"
         ${TOOL} train --output x.model --classifier knn --rounds 5 ${TETRA} ${LABELING}/tetrahedron.labels)
cli_test(train_knn--without-hks failure "--without-hks is for --classifier forest or xgboost"
         ${TOOL} train --output x.model --classifier knn --without-hks ${TETRA} ${LABELING}/tetrahedron.labels)
cli_test(train_forest_rounds failure "--rounds is for --classifier xgboost \\(boosting rounds: the default forest takes --trees\\)"
         ${TOOL} train --output x.model --classifier forest --rounds 5 ${TETRA} ${LABELING}/tetrahedron.labels)
# The forest is the default classifier: --rounds alone is refused as with it.
cli_test(train_default_rounds failure "--rounds is for --classifier xgboost \\(boosting rounds: the default forest takes --trees\\)"
         ${TOOL} train --output x.model --rounds 5 ${TETRA} ${LABELING}/tetrahedron.labels)
cli_test(train_trees_without_forest failure "--trees is for --classifier forest \\(the default\\)"
         ${TOOL} train --output x.model --classifier xgboost --trees 5 ${TETRA} ${LABELING}/tetrahedron.labels)
cli_test(train_forest_no_trees failure "option --trees must be between 1 and 10000, not 0"
         ${TOOL} train --output x.model --classifier forest --trees 0 ${TETRA} ${LABELING}/tetrahedron.labels)
cli_test(train_quads failure "the face features need a triangle mesh"
         bash -c "yes 0 | head -n 25 > ${CMAKE_CURRENT_BINARY_DIR}/quads.lab && $<TARGET_FILE:toposig> train --output ${CMAKE_CURRENT_BINARY_DIR}/never.model ${TOPOSIG_TEST_DATA}/torus_quad.off ${CMAKE_CURRENT_BINARY_DIR}/quads.lab")
cli_test(label_not_a_model failure "not a toposig labeling model"
         ${TOOL} label ${LABELING}/not_a_model.model ${TETRA} --output ${CMAKE_CURRENT_BINARY_DIR}/never.lab)
cli_test(label_unknown_classifier failure "unknown classifier \"svm\""
         ${TOOL} label ${LABELING}/unknown_classifier.model ${TETRA} --output ${CMAKE_CURRENT_BINARY_DIR}/never.lab)
cli_test(label_model_mismatch failure "the model was trained on other features"
         ${TOOL} label ${LABELING}/other_features.model ${TETRA} --output ${CMAKE_CURRENT_BINARY_DIR}/never.lab)
cli_test(label_truncated_model failure "model file truncated"
         ${TOOL} label ${LABELING}/truncated.model ${TETRA} --output ${CMAKE_CURRENT_BINARY_DIR}/never.lab)
cli_test(label_no_output failure "--output LABELS is required" ${TOOL} label ${LABELING}/other_features.model ${TETRA})
cli_test(label_output_twice failure "--output and -o both given" ${TOOL} label ${LABELING}/other_features.model ${TETRA} --output x.lab -o y.lab)
cli_test(features_bad_vertex_signatures failure "shape \\(4, 2\\) where the vertex signatures .* have \\(4, 21\\)"
         bash -c "$<TARGET_FILE:toposig> signatures ${TETRA} --dim 2 -o ${CMAKE_CURRENT_BINARY_DIR}/tetra2.npy && $<TARGET_FILE:toposig> features ${TETRA_OUTWARD} --vertex-signatures ${CMAKE_CURRENT_BINARY_DIR}/tetra2.npy")
cli_test(features_vertex_signatures_without_ecc failure "a pair term is above half the eccentricity"
         bash -c "$<TARGET_FILE:toposig> signatures ${TOPOSIG_TEST_DATA}/knot.off --dim 21 --no-log --quiet -o ${OUT}/knot_noecc.npy && $<TARGET_FILE:toposig> features ${TOPOSIG_TEST_DATA}/knot.off --without-hks --quiet --vertex-signatures ${OUT}/knot_noecc.npy")
cli_test(features_vertex_signatures_log failure "at vertex 0, column 0 is [0-9.e+-]+ where its Dijkstra signature has [0-9.e+-]+: of other distances \\(--distance\\), log-scaled, or not of"
         bash -c "$<TARGET_FILE:toposig> signatures ${TOPOSIG_TEST_DATA}/bunny.off --dim 21 --ecc --quiet -o ${OUT}/bunny_log.npy && $<TARGET_FILE:toposig> features ${TOPOSIG_TEST_DATA}/bunny.off --without-hks --quiet --vertex-signatures ${OUT}/bunny_log.npy")
cli_test(features_vertex_signatures_heat failure "at vertex 0, column [0-9]+ is [0-9.e+-]+ where its Dijkstra signature has"
         bash -c "$<TARGET_FILE:toposig> signatures ${TOPOSIG_TEST_DATA}/bunny.off --dim 21 --ecc --no-log --distance heat --quiet -o ${OUT}/bunny_heat.npy && $<TARGET_FILE:toposig> features ${TOPOSIG_TEST_DATA}/bunny.off --without-hks --quiet --vertex-signatures ${OUT}/bunny_heat.npy")
cli_test(features_vertex_signatures_two_components success "8 faces, 46 features"
         bash -c "$<TARGET_FILE:toposig> signatures ${TOPOSIG_TEST_DATA}/two_tetrahedra.off --dim 21 --ecc --no-log -o ${OUT}/two.npy && $<TARGET_FILE:toposig> features ${TOPOSIG_TEST_DATA}/two_tetrahedra.off --without-hks --vertex-signatures ${OUT}/two.npy -o ${OUT}/two_features.npy")
cli_test(train_label_too_large failure "big.labels line 4: \"5000\" is not a label \\(a whole number from 0 to 1023\\)"
         bash -c "printf '0\\n1\\n0\\n5000\\n' > ${OUT}/big.labels && $<TARGET_FILE:toposig> train --output ${OUT}/never.model ${TETRA} ${OUT}/big.labels")
cli_test(train_smoothness_list failure "--smoothness must be a finite number >= 0, not \"1,2\""
         ${TOOL} train --output x.model --smoothness 1,2 ${TETRA} ${LABELING}/tetrahedron.labels)
cli_test(train_grid_one_shape failure "--smoothness-grid needs two training shapes or more"
         ${TOOL} train --output x.model --smoothness-grid 0,1 ${TETRA} ${LABELING}/tetrahedron.labels)
cli_test(train_segmentations_missing failure "--segmentations [^ ]*labeling: no tetrahedron.seg nor tetrahedron_\\*.seg for "
         ${TOOL} train --output x.model --segmentations ${LABELING} ${TETRA} ${LABELING}/tetrahedron.labels ${TETRA} ${LABELING}/tetrahedron.labels)
cli_test(train_segmentations_not_a_folder failure "--segmentations [^ ]*tetrahedron.labels: not a folder"
         ${TOOL} train --output x.model --segmentations ${LABELING}/tetrahedron.labels ${TETRA} ${LABELING}/tetrahedron.labels ${TETRA} ${LABELING}/tetrahedron.labels)
cli_test(train_segmentations_with_smoothness failure "--segmentations serve to choose the CRF weight, which --smoothness gives"
         ${TOOL} train --output x.model --smoothness 1 --segmentations ${LABELING} ${TETRA} ${LABELING}/tetrahedron.labels ${TETRA} ${LABELING}/tetrahedron.labels)
cli_test(train_segmentations_knn failure "the knn classifier has no CRF smoothness"
         ${TOOL} train --output x.model --classifier knn --segmentations ${LABELING} ${TETRA} ${LABELING}/tetrahedron.labels)
# One byte of a model's payload changed: refused by its checksum, before the classifier reads it.
cli_test(label_corrupt_model failure "corrupt model file \\(its payload does not match its checksum\\)"
         bash -c "m=${OUT}/corrupt.model && $<TARGET_FILE:toposig> train --output $m --classifier knn --quiet ${TETRA} ${LABELING}/tetrahedron.labels && n=$(stat -c %s $m) && b=$(tail -c 9 $m | head -c 1 | od -An -tu1 | tr -d ' ') && c=$([ $b = 0 ] && echo '\\001' || echo '\\000') && printf $c | dd of=$m bs=1 seek=$((n - 9)) conv=notrunc status=none && $<TARGET_FILE:toposig> label $m ${TETRA} --output ${OUT}/never.lab --quiet")
# A model of version 3 (before the signature values were recorded: raw ones) is
# read as raw: its feature names then match those `label` computes.
# A model trained on MESH (with TRAIN_OPTIONS) and tetrahedron.labels, rewritten
# as version 2 (no checksum) with the corruption MODE of make_version_2_model.py,
# then labeled: refused with a message matching REGEX.
function(corrupt_model_test name regex mode mesh train_options)
  cli_test(${name} failure "${regex}"
           bash -c "m=${OUT}/${mode}4.model && $<TARGET_FILE:toposig> train --output $m ${train_options} --quiet ${mesh} ${LABELING}/tetrahedron.labels && /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/make_version_2_model.py $m ${OUT}/${mode}2.model ${mode} && $<TARGET_FILE:toposig> label ${OUT}/${mode}2.model ${mesh} --output ${OUT}/never.lab --quiet")
endfunction()
# kNN data holding a NaN: refused, not a silently wrong neighbour.
corrupt_model_test(label_version_2_model_nan "the model's kNN data has a non-finite value \\(training face 0, feature 0\\)"
                   nan ${TETRA} "--classifier knn --signature-values raw")
# UBJSON announcing a key longer than the bytes: refused before XGBoost's
# loader, which would read past them.
corrupt_model_test(label_version_2_model_key_length "corrupt model file \\(its XGBoost payload is not well-formed UBJSON: a key length of 4294967303 with [0-9]+ bytes left at byte 10\\)"
                   key-length ${TETRA_OUTWARD} "--classifier xgboost --without-signature")
# The first tree with a child out of range: refused before XGBoost's
# predictor, which would follow it.
corrupt_model_test(label_version_2_model_child_index "corrupt model file \\(its XGBoost payload is not a model XGBoost can use: tree 0, node 0: a child index of 5 for 1 nodes\\)"
                   child-index ${TETRA_OUTWARD} "--classifier xgboost --without-signature")
# A forest whose trees are not whole layers of num_parallel_tree trees a label.
corrupt_model_test(label_version_2_model_layers "corrupt model file \\(its XGBoost payload is not a model XGBoost can use: 60 trees are not whole layers of num_parallel_tree \\(29\\) trees for each of 2 labels\\)"
                   layers ${TETRA_OUTWARD} "--trees 30 --without-signature")
# Version 2 copies of a trained model, corrupted where XGBoost 1.7 trusts the
# model (a parent, the categories, a char marker read signed): each refused by name.
cli_test(label_version_2_models_corrupt_trees success "parent: status 2: [^\\n]*tree 0, node 1: its parent is 2147483632, not the node 0 whose child it is\\)\\ncategories: status 2: [^\\n]*tree 0: categories_nodes is not empty[^\\n]*\\nchar-marker: status 2: [^\\n]*not well-formed UBJSON: a marker XGBoost does not read \\('C'\\) at byte [0-9]+\\)\\n"
         bash ${CMAKE_CURRENT_SOURCE_DIR}/corrupt_xgboost_models.sh ${TOOL} ${TOPOSIG_TEST_DATA}/elephant.off ${OUT}/corrupt_xgboost)
# A model that passes these checks but that XGBoost refuses (its version a typed
# array, XGBoost wants an untyped one): XGBoost's own message, without its stack trace.
cli_test(label_ubjson_not_xgboost failure "XGBoost loading the model: (?![\\s\\S]*Stack trace)"
         ${TOOL} label ${LABELING}/xgboost_typed_version_v2.model ${TETRA_OUTWARD} --output ${OUT}/never.lab --quiet)
cli_test(label_truncated_ubjson failure "corrupt model file \\(its XGBoost payload is not well-formed UBJSON: the bytes end inside a key length at byte 294\\)"
         ${TOOL} label ${LABELING}/truncated_xgboost_v2.model ${TETRA_OUTWARD} --output ${OUT}/never.lab --quiet)
cli_test(label_version_3_model success "^same labels\\n$"
         bash -c "m=${OUT}/raw.model && $<TARGET_FILE:toposig> train --output $m --classifier knn --signature-values raw --quiet ${TETRA} ${LABELING}/tetrahedron.labels && $<TARGET_FILE:toposig> label $m ${TETRA} --output ${OUT}/raw.lab --quiet && sed -e '1s/ 6$/ 3/' -e '/^signature_values /d' -e '/^signature_radii /d' -e '/^feature_definitions /d' $m > ${OUT}/v3.model && head -1 ${OUT}/v3.model | grep -q 'model 3$' && $<TARGET_FILE:toposig> label ${OUT}/v3.model ${TETRA} --output ${OUT}/v3.lab --quiet && cmp ${OUT}/raw.lab ${OUT}/v3.lab && echo same labels")
# A model of version 4 (before the signature radii were recorded: the global
# signature alone) labels as the same model of version 6.
cli_test(label_version_4_model success "^same labels\\n$"
         bash -c "m=${OUT}/v5.model && $<TARGET_FILE:toposig> train --output $m --classifier knn --quiet ${TETRA} ${LABELING}/tetrahedron.labels && $<TARGET_FILE:toposig> label $m ${TETRA} --output ${OUT}/v5.lab --quiet && grep -a -q '^signature_radii global$' $m && sed -e '1s/ 6$/ 4/' -e '/^signature_radii /d' -e '/^feature_definitions /d' $m > ${OUT}/v4.model && head -1 ${OUT}/v4.model | grep -q 'model 4$' && $<TARGET_FILE:toposig> label ${OUT}/v4.model ${TETRA} --output ${OUT}/v4.lab --quiet && cmp ${OUT}/v5.lab ${OUT}/v4.lab && echo same labels")
# Version 6 records the definitions of the features: a model of features
# defined otherwise is refused; a version 5 file, which does not record them, is read.
cli_test(label_model_of_other_feature_definitions failure "a model of features defined otherwise \\(old-vertex-signatures-v1:[^)]*\\) than this toposig computes \\(vertex-signatures-v1:[^)]*\\): train it again"
         bash -c "m=${OUT}/defs.model && $<TARGET_FILE:toposig> train --output $m --classifier knn --quiet ${TETRA} ${LABELING}/tetrahedron.labels && sed -i 's/^feature_definitions /feature_definitions old-/' $m && $<TARGET_FILE:toposig> label $m ${TETRA} --output ${OUT}/never.lab --quiet")
cli_test(label_version_5_model success "^same labels\\n$"
         bash -c "m=${OUT}/v6.model && $<TARGET_FILE:toposig> train --output $m --classifier knn --quiet ${TETRA} ${LABELING}/tetrahedron.labels && $<TARGET_FILE:toposig> label $m ${TETRA} --output ${OUT}/v6.lab --quiet && sed -e '1s/ 6$/ 5/' -e '/^feature_definitions /d' $m > ${OUT}/v5only.model && head -1 ${OUT}/v5only.model | grep -q 'model 5$' && $<TARGET_FILE:toposig> label ${OUT}/v5only.model ${TETRA} --output ${OUT}/v5only.lab --quiet && cmp ${OUT}/v6.lab ${OUT}/v5only.lab && echo same labels")
cli_test(label_model_without_signature_radii failure "malformed model file \\(expected the field \"signature_radii\"\\)"
         bash -c "m=${OUT}/nosr.model && $<TARGET_FILE:toposig> train --output $m --classifier knn --quiet ${TETRA} ${LABELING}/tetrahedron.labels && sed -i '/^signature_radii /d' $m && $<TARGET_FILE:toposig> label $m ${TETRA} --output ${OUT}/never.lab --quiet")
cli_test(label_model_without_signature_values failure "malformed model file \\(expected the field \"signature_values\"\\)"
         bash -c "m=${OUT}/nosv.model && $<TARGET_FILE:toposig> train --output $m --classifier knn --quiet ${TETRA} ${LABELING}/tetrahedron.labels && sed -i '/^signature_values /d' $m && $<TARGET_FILE:toposig> label $m ${TETRA} --output ${OUT}/never.lab --quiet")
# Without the signature the model says so ("none"), and labels with it.
cli_test(train_without_signature_values_none success "^signature_values none\\nlabeled\\n$"
         bash -c "m=${OUT}/none.model && $<TARGET_FILE:toposig> train --output $m --without-signature --quiet ${TETRA_OUTWARD} ${LABELING}/tetrahedron.labels && grep -a '^signature_values ' $m && $<TARGET_FILE:toposig> label $m ${TETRA_OUTWARD} --output ${OUT}/none.lab --quiet && echo labeled")
cli_test(label_bad_signature_values failure "malformed model file \\(signature_values \"linear\", not quantiles or raw\\)"
         bash -c "m=${OUT}/linear.model && $<TARGET_FILE:toposig> train --output $m --classifier knn --quiet ${TETRA} ${LABELING}/tetrahedron.labels && sed -i 's/^signature_values quantiles$/signature_values linear/' $m && $<TARGET_FILE:toposig> label $m ${TETRA} --output ${OUT}/never.lab --quiet")
cli_test(features_signature_dim failure "--signature-dim must be between 1 and 20" ${TOOL} features ${TETRA} --signature-dim 21)
# Shape matching: a mesh and a rigidly moved, re-indexed copy, whose true map
# is known; the pipeline must find it (every vertex, so the mean error is 0),
# and evaluate-map must give 0 for the true map.
set(MOVED ${CMAKE_CURRENT_BINARY_DIR}/elephant_moved)
set(MAKE_MOVED "/usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/make_moved_copy.py ${TOPOSIG_TEST_DATA}/elephant.off ${MOVED}")
cli_test(match_help success "usage: toposig match SOURCE TARGET --output MAP" ${TOOL} match --help)
cli_test(evaluate_map_help success "usage: toposig evaluate-map" ${TOOL} evaluate-map -h)
cli_test(match_moved_copy success "map [^ ]*elephant_moved.map: mean 0 symmetry-aware 0. within 0.05: 1 .*\\nmap [^ ]*truth.txt: mean 0 "
         bash -c "${MAKE_MOVED} && $<TARGET_FILE:toposig> match ${TOPOSIG_TEST_DATA}/elephant.off ${MOVED}.off --output ${MOVED}.map --basis-size 60 --fmap-size 30 --icp 5 --quiet && $<TARGET_FILE:toposig> evaluate-map ${TOPOSIG_TEST_DATA}/elephant.off ${MOVED}.off ${MOVED}.map ${MOVED}.truth.txt --truth ${MOVED}.src.vts ${MOVED}.tgt.vts")
cli_test(match_one_mesh failure "a SOURCE and a TARGET mesh are needed" ${TOOL} match ${TOPOSIG_TEST_DATA}/elephant.off --output x.txt)
cli_test(match_signature_dim_without_signature failure "--signature-dim is for the signature: not with --without-signature"
         ${TOOL} match ${TOPOSIG_TEST_DATA}/elephant.off ${TOPOSIG_TEST_DATA}/elephant.off --output x.txt --without-signature
         --signature-dim 5)
cli_test(match_no_output failure "--output MAP is needed" ${TOOL} match ${TOPOSIG_TEST_DATA}/elephant.off ${TOPOSIG_TEST_DATA}/elephant.off)
cli_test(match_overflowing_weight failure "the map is not finite"
         ${TOOL} match ${TOPOSIG_TEST_DATA}/elephant.off ${TOPOSIG_TEST_DATA}/elephant.off -o ${OUT}/never.map --basis-size 10 --fmap-size 5 --zoomout-start 5 --signature-weight 1e200 --quiet)
cli_test(match_zoomout_start_above_fmap_size failure "--zoomout-start 20 is above --fmap-size 10"
         ${TOOL} match ${TOPOSIG_TEST_DATA}/elephant.off ${TOPOSIG_TEST_DATA}/elephant.off -o x.map --fmap-size 10 --zoomout-start 20)
cli_test(match_zoomout_options_without_zoomout failure "--zoomout-start and --zoomout-step are for ZoomOut"
         ${TOOL} match ${TOPOSIG_TEST_DATA}/elephant.off ${TOPOSIG_TEST_DATA}/elephant.off -o x.map --no-zoomout --zoomout-start 5)
# A basis below the default map size of 30: the map size follows it.
cli_test(match_small_basis_default_map_size success "functional map and refinement in"
         ${TOOL} match ${TOPOSIG_TEST_DATA}/elephant.off ${TOPOSIG_TEST_DATA}/elephant.off -o ${OUT}/small_basis.map --basis-size 20 --without-signature)
# Refining a map needs the bases only: no signatures computed.
cli_test(match_refine_without_signatures success "^source: 2775 vertices, basis and descriptors in [^\\n]* s\\ntarget: 2775 vertices, basis and descriptors in "
         bash -c "seq 0 2774 > ${OUT}/identity_elephant.map && $<TARGET_FILE:toposig> match ${TOPOSIG_TEST_DATA}/elephant.off ${TOPOSIG_TEST_DATA}/elephant.off -o ${OUT}/refined.map --refine-map ${OUT}/identity_elephant.map")
cli_test(match_refine_with_signature_dim failure "--signature-dim is for the estimation of the map, which --refine-map skips"
         ${TOOL} match ${TOPOSIG_TEST_DATA}/elephant.off ${TOPOSIG_TEST_DATA}/elephant.off -o x.map --refine-map m.map --signature-dim 5)
cli_test(match_refine_with_alpha failure "--alpha is for the estimation of the map, which --refine-map skips"
         ${TOOL} match ${TOPOSIG_TEST_DATA}/elephant.off ${TOPOSIG_TEST_DATA}/elephant.off -o x.map --refine-map m.map --alpha 2)
cli_test(evaluate_map_curve_checked_first failure "^toposig evaluate-map: cannot write ${OUT}/no_such_folder/c.csv: its folder ${OUT}/no_such_folder does not exist\\n$"
         bash -c "printf '0\\n1\\n2\\n3\\n' > ${OUT}/identity.map && printf '1\\n2\\n' > ${OUT}/two.vts && $<TARGET_FILE:toposig> evaluate-map ${TETRA} ${TETRA} ${OUT}/identity.map --truth ${OUT}/two.vts ${OUT}/two.vts --curve ${OUT}/no_such_folder/c.csv")
cli_test(train_smoothness_grid_twice failure "--smoothness-grid lists 0.0 twice"
         ${TOOL} train --output x.model --smoothness-grid 0,0.0 ${TETRA} ${LABELING}/tetrahedron.labels)
cli_test(evaluate_map_truth_twice failure "--truth given twice"
         ${TOOL} evaluate-map ${TETRA} ${TETRA} m.map --truth a.vts b.vts --truth c.vts d.vts)
cli_test(match_quads failure "not a triangle" ${TOOL} match ${TOPOSIG_TEST_DATA}/torus_quad.off ${TOPOSIG_TEST_DATA}/elephant.off -o x.txt)
cli_test(match_small_mesh failure "--basis-size 120 needs meshes of more vertices \\(4\\)" ${TOOL} match ${TOPOSIG_TEST_DATA}/tetrahedron.off ${TOPOSIG_TEST_DATA}/elephant.off -o x.txt)
cli_test(match_bad_alpha failure "--alpha must be a finite number >= 0" ${TOOL} match ${TOPOSIG_TEST_DATA}/elephant.off ${TOPOSIG_TEST_DATA}/elephant.off -o x.txt --alpha -1)
cli_test(match_bad_mesh failure "cannot read .*nan_coordinate" ${TOOL} match ${BAD}/nan_coordinate.off ${TOPOSIG_TEST_DATA}/elephant.off -o x.txt)
# learn-weights on the moved copy (its own files: tests may run in parallel),
# then match with the weights; a weights file for other probes, or malformed, is refused.
set(MOVED_LW ${CMAKE_CURRENT_BINARY_DIR}/elephant_moved_lw)
set(LW_OPTIONS "--basis-size 60 --fmap-size 30 --quiet")
cli_test(learn_weights_help success "usage: toposig learn-weights --output W" ${TOOL} learn-weights --help)
cli_test(learn_weights_then_match success "^toposig-probe-weights 1 hks 25 wks 25 signature 10\\n60\\nrefused: .*is for probe functions \"hks 25 wks 25 signature 10\", this match has \"hks 25 wks 25 signature 0\".*\\npoints: 2775\\nmap [^ ]*lw.map: mean 0 symmetry-aware 0. within 0.05: 1 "
         bash -c "/usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/make_moved_copy.py ${TOPOSIG_TEST_DATA}/elephant.off ${MOVED_LW} && $<TARGET_FILE:toposig> learn-weights -o ${MOVED_LW}.w ${LW_OPTIONS} ${TOPOSIG_TEST_DATA}/elephant.off ${MOVED_LW}.off ${MOVED_LW}.src.vts ${MOVED_LW}.tgt.vts && head -1 ${MOVED_LW}.w && tail -n +2 ${MOVED_LW}.w | wc -l && ( $<TARGET_FILE:toposig> match ${TOPOSIG_TEST_DATA}/elephant.off ${MOVED_LW}.off -o ${MOVED_LW}.map ${LW_OPTIONS} --without-signature --probe-weights ${MOVED_LW}.w > ${MOVED_LW}.err 2>&1 || echo refused: $(cat ${MOVED_LW}.err) ) && $<TARGET_FILE:toposig> match ${TOPOSIG_TEST_DATA}/elephant.off ${MOVED_LW}.off -o ${MOVED_LW}.map --icp 5 ${LW_OPTIONS} --probe-weights ${MOVED_LW}.w && $<TARGET_FILE:toposig> evaluate-map ${TOPOSIG_TEST_DATA}/elephant.off ${MOVED_LW}.off ${MOVED_LW}.map --truth ${MOVED_LW}.src.vts ${MOVED_LW}.tgt.vts")
# Every source point sent to one target vertex: the map is undetermined.
cli_test(learn_weights_one_target_vertex failure "lw1.same.vts gives 1 distinct vertex, fewer than --fmap-size 30"
         bash -c "/usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/make_moved_copy.py ${TOPOSIG_TEST_DATA}/elephant.off ${OUT}/lw1 && sed 's/.*/7/' ${OUT}/lw1.tgt.vts > ${OUT}/lw1.same.vts && $<TARGET_FILE:toposig> learn-weights -o ${OUT}/never.w ${LW_OPTIONS} ${TOPOSIG_TEST_DATA}/elephant.off ${OUT}/lw1.off ${OUT}/lw1.src.vts ${OUT}/lw1.same.vts")
cli_test(learn_weights_three_files failure "four files each \\(3 given"
         ${TOOL} learn-weights -o x.w ${TOPOSIG_TEST_DATA}/elephant.off ${TOPOSIG_TEST_DATA}/elephant.off a.vts)
cli_test(learn_weights_no_output failure "--output W is needed" ${TOOL} learn-weights ${TOPOSIG_TEST_DATA}/elephant.off)
cli_test(match_weights_not_a_weights_file failure "expect.sh is not a weights file of toposig learn-weights"
         ${TOOL} match ${TOPOSIG_TEST_DATA}/elephant.off ${TOPOSIG_TEST_DATA}/elephant.off -o x.txt --basis-size 40 --probe-weights ${CMAKE_CURRENT_SOURCE_DIR}/expect.sh)
cli_test(match_weights_malformed failure "bad.w line 3: \"-2\" is not one positive weight"
         bash -c "printf 'toposig-probe-weights 1 hks 25 wks 25 signature 10\\n1\\n-2\\n' > ${CMAKE_CURRENT_BINARY_DIR}/bad.w && $<TARGET_FILE:toposig> match ${TOPOSIG_TEST_DATA}/elephant.off ${TOPOSIG_TEST_DATA}/elephant.off -o x.txt --basis-size 40 --probe-weights ${CMAKE_CURRENT_BINARY_DIR}/bad.w")
cli_test(match_weights_truncated failure "short.w has 2 weights for 60 probe functions \\(truncated\\?\\)"
         bash -c "printf 'toposig-probe-weights 1 hks 25 wks 25 signature 10\\n1\\n2\\n' > ${CMAKE_CURRENT_BINARY_DIR}/short.w && $<TARGET_FILE:toposig> match ${TOPOSIG_TEST_DATA}/elephant.off ${TOPOSIG_TEST_DATA}/elephant.off -o x.txt --basis-size 40 --probe-weights ${CMAKE_CURRENT_BINARY_DIR}/short.w")
cli_test(match_weights_and_signature_weight failure "--signature-weight and --probe-weights both given"
         ${TOOL} match ${TOPOSIG_TEST_DATA}/elephant.off ${TOPOSIG_TEST_DATA}/elephant.off -o x.txt --signature-weight 2 --probe-weights x.w)
cli_test(evaluate_no_truth failure "--truth SRC.vts TGT.vts is needed" ${TOOL} evaluate-map ${TOPOSIG_TEST_DATA}/knot.off ${TOPOSIG_TEST_DATA}/knot.off ${CMAKE_CURRENT_SOURCE_DIR}/expect.sh)
cli_test(evaluate_truth_with_value failure "expect.sh line [0-9]+: .*: one value per line expected"
         ${TOOL} evaluate-map ${TOPOSIG_TEST_DATA}/knot.off ${TOPOSIG_TEST_DATA}/knot.off ${CMAKE_CURRENT_SOURCE_DIR}/expect.sh --truth=a.vts b.vts)
cli_test(evaluate_truth_one_file failure "--truth needs two files" ${TOOL} evaluate-map ${TOPOSIG_TEST_DATA}/knot.off ${TOPOSIG_TEST_DATA}/knot.off x.txt --truth a.vts)
cli_test(evaluate_bad_map failure "expect.sh line [0-9]+: \".*\": one value per line expected" ${TOOL} evaluate-map ${TOPOSIG_TEST_DATA}/knot.off ${TOPOSIG_TEST_DATA}/knot.off ${CMAKE_CURRENT_SOURCE_DIR}/expect.sh --truth a.vts b.vts)
cli_test(evaluate_short_map failure "has 5 lines for the 2080 source vertices"
         bash -c "printf '0\\n1\\n2\\n3\\n4\\n' > ${CMAKE_CURRENT_BINARY_DIR}/short.map && $<TARGET_FILE:toposig> evaluate-map ${TOPOSIG_TEST_DATA}/knot.off ${TOPOSIG_TEST_DATA}/knot.off ${CMAKE_CURRENT_BINARY_DIR}/short.map --truth a.vts b.vts")
cli_test(evaluate_vts_out_of_range failure "bad.vts line 2: \"9999\" is not a vertex id \\(a whole number from 1 to 2080\\)"
         bash -c "seq 0 2079 > ${CMAKE_CURRENT_BINARY_DIR}/id.map && printf '1\\n9999\\n' > ${CMAKE_CURRENT_BINARY_DIR}/bad.vts && $<TARGET_FILE:toposig> evaluate-map ${TOPOSIG_TEST_DATA}/knot.off ${TOPOSIG_TEST_DATA}/knot.off ${CMAKE_CURRENT_BINARY_DIR}/id.map --truth ${CMAKE_CURRENT_BINARY_DIR}/bad.vts ${CMAKE_CURRENT_BINARY_DIR}/bad.vts")
cli_test(evaluate_vts_counts_differ failure "different numbers of points \\(2, 3\\)"
         bash -c "seq 0 2079 > ${CMAKE_CURRENT_BINARY_DIR}/id2.map && printf '1\\n2\\n' > ${CMAKE_CURRENT_BINARY_DIR}/two.vts && printf '1\\n2\\n3\\n' > ${CMAKE_CURRENT_BINARY_DIR}/three.vts && $<TARGET_FILE:toposig> evaluate-map ${TOPOSIG_TEST_DATA}/knot.off ${TOPOSIG_TEST_DATA}/knot.off ${CMAKE_CURRENT_BINARY_DIR}/id2.map --truth ${CMAKE_CURRENT_BINARY_DIR}/two.vts ${CMAKE_CURRENT_BINARY_DIR}/three.vts")
