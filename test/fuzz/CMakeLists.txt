# The libFuzzer targets (clang only), built by the fuzz_build test in a build
# folder of its own with -DTOPOSIG_BUILD_FUZZER=ON.
set(TOPOSIG_CLI_DIR ${PROJECT_SOURCE_DIR}/src/toposig)
add_executable(fuzz_mesh_reader fuzz_mesh_reader.cpp
  ${TOPOSIG_CLI_DIR}/Mesh_io.cpp ${TOPOSIG_CLI_DIR}/Mesh_builder.cpp ${TOPOSIG_CLI_DIR}/Ply_check.cpp ${TOPOSIG_CLI_DIR}/Command_line.cpp)
target_compile_definitions(fuzz_mesh_reader PRIVATE
  TOPOSIG_DEFAULT_MESH="${PROJECT_SOURCE_DIR}/examples/data/hand.off")
add_executable(fuzz_text_readers fuzz_text_readers.cpp
  ${TOPOSIG_CLI_DIR}/Array_io.cpp ${TOPOSIG_CLI_DIR}/Command_line.cpp ${TOPOSIG_CLI_DIR}/Diagram_io.cpp
  ${TOPOSIG_CLI_DIR}/Labeling_model.cpp ${TOPOSIG_CLI_DIR}/Output_file.cpp ${TOPOSIG_CLI_DIR}/Signature_radii.cpp
  ${TOPOSIG_CLI_DIR}/Xgboost_model_check.cpp)
foreach(fuzzer fuzz_mesh_reader fuzz_text_readers)
  target_link_libraries(${fuzzer} PRIVATE CGAL::Topological_signatures_3)
  target_compile_options(${fuzzer} PRIVATE -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)
  target_link_options(${fuzzer} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()
add_custom_target(fuzzers DEPENDS fuzz_mesh_reader fuzz_text_readers)
