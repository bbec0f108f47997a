# The tool's code beside the package: what its commands share, compiled once
# into static libraries that the tool, the tests and the fuzzers link.
#   io/        mesh, diagram, array, index-file and matching files, output
#              files, progress
#   labeling/  per-face features, labeling models and the XGBoost classifier
#   toposig/   the commands, one file each, and main()

add_library(toposig_io STATIC
  io/Array_io.cpp
  io/Diagram_io.cpp
  io/Matching_files.cpp
  io/Mesh_builder.cpp
  io/Mesh_io.cpp
  io/Output_file.cpp
  io/Ply_check.cpp
  io/Progress.cpp
  io/Sampling.cpp
  io/Text_input.cpp)
target_include_directories(toposig_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/io)
target_link_libraries(toposig_io PUBLIC CGAL::Topological_signatures_3)
target_compile_definitions(toposig_io PRIVATE
  TOPOSIG_DEFAULT_MESH="${PROJECT_SOURCE_DIR}/examples/data/hand.off")

# XGBoost (Debian libxgboost-dev) is the classifier of `toposig train` and `label`.
# Found by hand: Debian's XGBoost CMake package names an `xgboost` program that
# the -dev package does not install, and fails.
find_path(XGBOOST_INCLUDE_DIR xgboost/c_api.h)
find_library(XGBOOST_LIBRARY xgboost)
if(NOT XGBOOST_INCLUDE_DIR OR NOT XGBOOST_LIBRARY)
  message(FATAL_ERROR "XGBoost not found: toposig train/label need it (Debian: apt-get install libxgboost-dev)")
endif()
add_library(toposig_labeling STATIC
  labeling/Face_features.cpp
  labeling/Face_hks.cpp
  labeling/Labeling_model.cpp
  labeling/Signature_radii.cpp
  labeling/Xgboost_classifier.cpp
  labeling/Xgboost_model_check.cpp)
target_include_directories(toposig_labeling PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/labeling)
target_include_directories(toposig_labeling SYSTEM PRIVATE ${XGBOOST_INCLUDE_DIR})
target_link_libraries(toposig_labeling PUBLIC toposig_io PRIVATE ${XGBOOST_LIBRARY})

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
target_link_libraries(toposig PRIVATE toposig_labeling toposig_io CLI11::CLI11)
# cairo draws `toposig render`; without it the tool is built without that command.
# GLOBAL: the tests (another directory) check for the same target.
find_package(PkgConfig)
if(PkgConfig_FOUND)
  pkg_check_modules(CAIRO IMPORTED_TARGET GLOBAL cairo)
endif()
if(TARGET PkgConfig::CAIRO)
  target_link_libraries(toposig PRIVATE PkgConfig::CAIRO)
  target_compile_definitions(toposig PRIVATE TOPOSIG_WITH_CAIRO)
else()
  message(STATUS "cairo not found: toposig is built without the render command")
endif()
install(TARGETS toposig RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
