# The libFuzzer targets (clang only), built by the fuzz_build test in a build
# folder of its own with -DTOPOSIG_BUILD_FUZZER=ON.
# They link the tool's static libraries, which this build compiles with the
# sanitizers and the fuzzer's coverage (the top-level CMakeLists.txt adds the flags).
add_executable(fuzz_mesh_reader fuzz_mesh_reader.cpp)
target_link_libraries(fuzz_mesh_reader PRIVATE toposig_io)
add_executable(fuzz_text_readers fuzz_text_readers.cpp)
target_link_libraries(fuzz_text_readers PRIVATE toposig_io)
foreach(fuzzer fuzz_mesh_reader fuzz_text_readers)
  target_compile_options(${fuzzer} PRIVATE -fsanitize=fuzzer)
  target_link_options(${fuzzer} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()
add_custom_target(fuzzers DEPENDS fuzz_mesh_reader fuzz_text_readers)
