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

cli_test(threads_byte_identical success "^identical\\n$"
         bash -c "$<TARGET_FILE:toposig> signatures ${TOPOSIG_TEST_DATA}/elephant.off --threads 1 -o ${CMAKE_CURRENT_BINARY_DIR}/t1.csv && $<TARGET_FILE:toposig> signatures ${TOPOSIG_TEST_DATA}/elephant.off --threads 2 -o ${CMAKE_CURRENT_BINARY_DIR}/t2.csv && cmp ${CMAKE_CURRENT_BINARY_DIR}/t1.csv ${CMAKE_CURRENT_BINARY_DIR}/t2.csv && echo identical")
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
cli_test(stability_bad_noise failure "--noise must be a non-negative number" ${TOOL} stability --noise -1)
cli_test(stability_map_without_second failure "--map needs --second" ${TOOL} stability --map x.txt)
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

foreach(bad empty truncated nan_coordinate inf_coordinate index_out_of_range huge_counts garbage wrong_counts)
  cli_test(bad_file_${bad} failure "toposig signatures: .*(cannot read|non-finite|empty)" ${TOOL} signatures ${BAD}/${bad}.off)
endforeach()
