foreach(example signatures_on_mesh persistence_on_graph pose_stability_tosca match_with_learned_weights
                bottleneck_of_two_vertices persistence_one_vertex_after_another match_two_meshes)
  add_executable(${example} ${example}.cpp)
  target_link_libraries(${example} PRIVATE CGAL::Topological_signatures_3)
  target_compile_definitions(${example} PRIVATE TOPOSIG_EXAMPLE_MESH="${CMAKE_CURRENT_SOURCE_DIR}/data/hand.off")
endforeach()
add_executable(train_and_label_faces train_and_label_faces.cpp)
target_link_libraries(train_and_label_faces PRIVATE CGAL::Topological_signatures_3_XGBoost_support)
target_compile_definitions(train_and_label_faces PRIVATE
  TOPOSIG_EXAMPLE_MESH="${CMAKE_CURRENT_SOURCE_DIR}/data/hand.off")
# Timings of the bottleneck distance against a simple baseline: built, never run as a test.
add_executable(bottleneck_benchmark benchmark/bottleneck_benchmark.cpp)
target_link_libraries(bottleneck_benchmark PRIVATE CGAL::Topological_signatures_3)
if(TOPOSIG_BUILD_TESTS)
  # Without an argument, from the build folder: the default mesh is found from anywhere.
  add_test(NAME example_signatures_on_mesh COMMAND signatures_on_mesh)
  add_test(NAME example_persistence_on_graph COMMAND persistence_on_graph)
  set_tests_properties(example_persistence_on_graph PROPERTIES PASS_REGULAR_EXPRESSION "\\(1, 4\\).*signature: 1.5 0 0")
  add_test(NAME example_match_with_learned_weights COMMAND match_with_learned_weights ${CMAKE_CURRENT_SOURCE_DIR}/data/hand.off)
  set_tests_properties(example_match_with_learned_weights PROPERTIES
                       PASS_REGULAR_EXPRESSION "60 probe weights learned.*\nunit weights: mean error [0-9.e-]+\nlearned weights: mean error [0-9.e-]+\n")
  add_test(NAME example_match_two_meshes COMMAND match_two_meshes ${CMAKE_CURRENT_SOURCE_DIR}/data/hand.off)
  set_tests_properties(example_match_two_meshes PROPERTIES
                       PASS_REGULAR_EXPRESSION "1197 vertices matched\nmean geodesic error: [0-9.e-]+ .*\nfraction within 0.05: (1|0\\.9[0-9]*)\n")
  add_test(NAME example_bottleneck_of_two_vertices COMMAND bottleneck_of_two_vertices)
  set_tests_properties(example_bottleneck_of_two_vertices PROPERTIES
                       PASS_REGULAR_EXPRESSION "bottleneck distance: [0-9.e-]+\n.*-> .*cost .*Theorem 3.2 holds")
  add_test(NAME example_persistence_one_vertex_after_another COMMAND persistence_one_vertex_after_another)
  set_tests_properties(example_persistence_one_vertex_after_another PROPERTIES
                       PASS_REGULAR_EXPRESSION "^vertex 0: [0-9]+ points, eccentricity [0-9.e-]+ \\(reached at vertex [0-9]+\\), most persistent hole [0-9.e-]+\n.*\nvertex 956: ")
  add_test(NAME example_train_and_label_faces COMMAND train_and_label_faces)
  set_tests_properties(example_train_and_label_faces PROPERTIES
                       PASS_REGULAR_EXPRESSION "^3 labels, CRF weight 0.1\naccuracy (1|0\\.(8[5-9]|9)[0-9]*)\nrand_index_error ")
endif()

# Benchmarks: built with the examples, run by hand (they time, they do not test).
# The forest comparison reads the features that psb_table1.py cached, through the tool's library.
add_executable(forest_comparison benchmark/forest_comparison.cpp)
target_link_libraries(forest_comparison PRIVATE toposig_io CGAL::Topological_signatures_3_XGBoost_support)
add_executable(subdivide_mesh benchmark/subdivide_mesh.cpp)
target_link_libraries(subdivide_mesh PRIVATE CGAL::CGAL)

add_executable(signature_benchmark benchmark/signature_benchmark.cpp)
target_link_libraries(signature_benchmark PRIVATE CGAL::Topological_signatures_3)
# The package's kd-tree against CGAL's Kd_tree on the package's queries.
add_executable(spatial_index_benchmark benchmark/spatial_index_benchmark.cpp)
target_link_libraries(spatial_index_benchmark PRIVATE CGAL::Topological_signatures_3)
target_compile_definitions(spatial_index_benchmark PRIVATE TOPOSIG_EXAMPLE_MESH="${CMAKE_CURRENT_SOURCE_DIR}/data/hand.off")

# The Python example: the signatures embedded by MDS, drawn with matplotlib.
if(TOPOSIG_PYTHON AND TOPOSIG_BUILD_TESTS)
  execute_process(COMMAND ${Python3_EXECUTABLE} -c "import matplotlib" RESULT_VARIABLE no_matplotlib
                  OUTPUT_QUIET ERROR_QUIET)
  if(no_matplotlib)
    message(STATUS "matplotlib not found: the Python example is not run (Debian: python3-matplotlib)")
  else()
    add_test(NAME example_python_signatures_mds
             COMMAND ${Python3_EXECUTABLE} -B ${CMAKE_CURRENT_SOURCE_DIR}/python/signatures_mds.py
                     ${CMAKE_CURRENT_SOURCE_DIR}/data/hand.off ${CMAKE_CURRENT_BINARY_DIR}/signatures_mds.png)
    set_tests_properties(example_python_signatures_mds PROPERTIES
      ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python"
      PASS_REGULAR_EXPRESSION "1197 signatures of 10 components\nwrote .*signatures_mds.png\n.*<= 2 d: True")
  endif()
endif()
