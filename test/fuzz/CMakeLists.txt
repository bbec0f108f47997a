# The libFuzzer target (clang only), built by the fuzz_build test in a build
# folder of its own with -DTOPOSIG_BUILD_FUZZER=ON.
add_executable(fuzz_mesh_reader fuzz_mesh_reader.cpp
  ${PROJECT_SOURCE_DIR}/src/toposig/Mesh_io.cpp ${PROJECT_SOURCE_DIR}/src/toposig/Ply_check.cpp
  ${PROJECT_SOURCE_DIR}/src/toposig/Command_line.cpp)
target_link_libraries(fuzz_mesh_reader PRIVATE CGAL::Topological_signatures_3)
target_compile_options(fuzz_mesh_reader PRIVATE -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)
target_link_options(fuzz_mesh_reader PRIVATE -fsanitize=fuzzer,address,undefined)
target_compile_definitions(fuzz_mesh_reader PRIVATE
  TOPOSIG_DEFAULT_MESH="${PROJECT_SOURCE_DIR}/examples/data/hand.off")
