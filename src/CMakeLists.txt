# The tool's code beside the package: what its commands share, compiled once
# into static libraries that the tool, the tests and the fuzzers link.
#   io/        mesh, diagram, array, index-file, matching and labeling files,
#              the per-face features' file cache, output files, progress
#   toposig/   the commands, one file each, and main()
#   view/      the page of `toposig view` (HTML, style, script), compiled into
#              the tool with three.js

add_library(toposig_io STATIC
  io/Array_io.cpp
  io/Checkpoint.cpp
  io/Diagram_io.cpp
  io/Diagram_svg.cpp
  io/Face_feature_files.cpp
  io/Label_files.cpp
  io/Matching_files.cpp
  io/Mesh_builder.cpp
  io/Mesh_io.cpp
  io/Mesh_picture.cpp
  io/Output_file.cpp
  io/Page_data.cpp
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
# The page of `toposig view` goes into the tool as strings, with three.js and
# its OrbitControls (Debian libjs-three): the tool alone writes whole pages.
find_file(TOPOSIG_THREE_JS three.min.js PATHS /usr/share/javascript/three NO_DEFAULT_PATH
  DOC "three.min.js (three.js UMD build, r111 or a later one that keeps examples/js)")
get_filename_component(three_directory "${TOPOSIG_THREE_JS}" DIRECTORY)
find_file(TOPOSIG_ORBIT_CONTROLS_JS OrbitControls.js PATHS "${three_directory}/examples/js/controls" NO_DEFAULT_PATH
  DOC "OrbitControls.js of three.js, the non-module build")
set(view_files
  page=${CMAKE_CURRENT_SOURCE_DIR}/view/view.html
  style=${CMAKE_CURRENT_SOURCE_DIR}/view/view.css
  view=${CMAKE_CURRENT_SOURCE_DIR}/view/view.js)
if(TOPOSIG_THREE_JS AND TOPOSIG_ORBIT_CONTROLS_JS)
  list(APPEND view_files three=${TOPOSIG_THREE_JS} orbit_controls=${TOPOSIG_ORBIT_CONTROLS_JS})
else()
  message(STATUS "three.js not found: toposig view will say that it cannot write pages (Debian: libjs-three)")
endif()
set(view_inputs ${view_files})
list(TRANSFORM view_inputs REPLACE "^[^=]*=" "")
string(REPLACE ";" "," view_assets_argument "${view_files}")
add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/View_assets.cpp
  COMMAND ${CMAKE_COMMAND} "-DASSETS=${view_assets_argument}" -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/View_assets.cpp
          -P ${CMAKE_CURRENT_SOURCE_DIR}/view/embed_assets.cmake
  DEPENDS ${view_inputs} ${CMAKE_CURRENT_SOURCE_DIR}/view/embed_assets.cmake
  COMMENT "Embedding the page of toposig view")

find_package(CLI11 CONFIG REQUIRED)
add_executable(toposig
  toposig/main.cpp
  toposig/Options.cpp
  toposig/Base_vertex_job.cpp
  toposig/Chunk_runner.cpp
  toposig/Mpi_job.cpp
  toposig/Vertex_outputs.cpp
  toposig/Merge_command.cpp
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
  toposig/Train_command.cpp
  toposig/View_command.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/View_assets.cpp)
target_include_directories(toposig PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/view)
# MPI (Debian libopenmpi-dev): signatures and diagrams share their chunks among
# the ranks of `mpirun -np R toposig ...`; without it the tool runs as one process.
option(TOPOSIG_WITH_MPI "Build toposig with MPI when it is found" ON)
if(TOPOSIG_WITH_MPI)
  find_package(MPI COMPONENTS CXX QUIET)
endif()
if(TOPOSIG_WITH_MPI AND MPI_CXX_FOUND)
  target_link_libraries(toposig PRIVATE MPI::MPI_CXX)
  target_compile_definitions(toposig PRIVATE TOPOSIG_WITH_MPI)
  set(TOPOSIG_MPI_BUILT ON CACHE INTERNAL "toposig is built with MPI")
else()
  message(STATUS "toposig without MPI (Debian: libopenmpi-dev)")
  set(TOPOSIG_MPI_BUILT OFF CACHE INTERNAL "toposig is built with MPI")
endif()
target_link_libraries(toposig PRIVATE toposig_io CGAL::Topological_signatures_3_XGBoost_support CLI11::CLI11)
install(TARGETS toposig RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

if(TOPOSIG_PYTHON)
  add_subdirectory(python)
endif()
