# The tool's code beside the package: what its commands share, compiled once
# into static libraries that the tool, the tests and the fuzzers link.
#   io/        mesh, diagram, array, index-file, matching and labeling files,
#              the per-face features' file cache, output files, progress
#   toposig/   the commands, one file each, and main()

add_library(toposig_io STATIC
  io/Array_io.cpp
  io/Diagram_io.cpp
  io/Diagram_svg.cpp
  io/Face_feature_files.cpp
  io/Label_files.cpp
  io/Matching_files.cpp
  io/Mesh_builder.cpp
  io/Mesh_io.cpp
  io/Mesh_picture.cpp
  io/Output_file.cpp
  io/Ply_check.cpp
  io/Progress.cpp
  io/Sampling.cpp
  io/Shape_cache.cpp
  io/Text_input.cpp)
target_include_directories(toposig_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/io)
target_link_libraries(toposig_io PUBLIC CGAL::Topological_signatures_3)
target_compile_definitions(toposig_io PRIVATE
  TOPOSIG_DEFAULT_MESH="${PROJECT_SOURCE_DIR}/examples/data/hand.off")
if(TOPOSIG_PYTHON)
  # Linked into the Python module, a shared library.
  set_target_properties(toposig_io PROPERTIES POSITION_INDEPENDENT_CODE ON)
endif()

# cairo draws the pictures of `toposig render`; without it that command says so.
# GLOBAL: the tests (another directory) check for the same target.
find_package(PkgConfig)
if(PkgConfig_FOUND)
  pkg_check_modules(CAIRO IMPORTED_TARGET GLOBAL cairo)
endif()
if(TARGET PkgConfig::CAIRO)
  target_link_libraries(toposig_io PRIVATE PkgConfig::CAIRO)
  target_compile_definitions(toposig_io PRIVATE TOPOSIG_WITH_CAIRO)
else()
  message(STATUS "cairo not found: toposig render will say that it cannot draw (Debian: libcairo2-dev)")
endif()

# CLI11 (Debian libcli11-dev, header-only): each option declared once, its help
# and checks from that declaration.
find_package(CLI11 CONFIG REQUIRED)
add_executable(toposig
  toposig/main.cpp
  toposig/Options.cpp
  toposig/Base_vertex_job.cpp
  toposig/Feature_options_cli.cpp
  toposig/Bottleneck_command.cpp
  toposig/Diagrams_command.cpp
  toposig/Evaluate_command.cpp
  toposig/Evaluate_map_command.cpp
  toposig/Features_command.cpp
  toposig/Info_command.cpp
  toposig/Label_command.cpp
  toposig/Learn_weights_command.cpp
  toposig/Match_command.cpp
  toposig/Matching_options.cpp
  toposig/Plot_command.cpp
  toposig/Render_command.cpp
  toposig/Signatures_command.cpp
  toposig/Stability_command.cpp
  toposig/Train_command.cpp)
target_link_libraries(toposig PRIVATE toposig_io CGAL::Topological_signatures_3_XGBoost_support CLI11::CLI11)
install(TARGETS toposig RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

if(TOPOSIG_PYTHON)
  add_subdirectory(python)
endif()
