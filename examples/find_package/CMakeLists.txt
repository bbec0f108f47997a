# A project that uses the installed package: the way a user's project would.
cmake_minimum_required(VERSION 3.16)
project(toposig_find_package_consumer LANGUAGES CXX)
find_package(Topological_signatures_3 1.0 REQUIRED)
add_executable(signatures_on_mesh ../signatures_on_mesh.cpp)
target_link_libraries(signatures_on_mesh PRIVATE CGAL::Topological_signatures_3)
target_compile_definitions(signatures_on_mesh PRIVATE TOPOSIG_EXAMPLE_MESH="${CMAKE_CURRENT_SOURCE_DIR}/../data/hand.off")
