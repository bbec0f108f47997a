add_executable(toposig
  toposig/main.cpp
  toposig/Command_line.cpp
  toposig/Output_file.cpp
  toposig/Mesh_io.cpp
  toposig/Mesh_builder.cpp
  toposig/Ply_check.cpp
  toposig/Diagram_io.cpp
  toposig/Array_io.cpp
  toposig/Info_command.cpp
  toposig/Signature_commands.cpp
  toposig/Stability_commands.cpp
  toposig/Plot_command.cpp
  toposig/Render_command.cpp
  toposig/Matching_commands.cpp
  toposig/Sampling.cpp
  toposig/Progress.cpp
  toposig/Face_features.cpp
  toposig/Face_hks.cpp
  toposig/Labeling_model.cpp
  toposig/Signature_radii.cpp
  toposig/Xgboost_model_check.cpp
  toposig/Xgboost_classifier.cpp
  toposig/Labeling_commands.cpp)
# XGBoost (Debian libxgboost-dev) is the classifier of `toposig train` and `label`.
# Found by hand: Debian's XGBoost CMake package names an `xgboost` program that
# the -dev package does not install, and fails.
find_path(XGBOOST_INCLUDE_DIR xgboost/c_api.h)
find_library(XGBOOST_LIBRARY xgboost)
if(NOT XGBOOST_INCLUDE_DIR OR NOT XGBOOST_LIBRARY)
  message(FATAL_ERROR "XGBoost not found: toposig train/label need it (Debian: apt-get install libxgboost-dev)")
endif()
target_include_directories(toposig SYSTEM PRIVATE ${XGBOOST_INCLUDE_DIR})
target_link_libraries(toposig PRIVATE CGAL::Topological_signatures_3 ${XGBOOST_LIBRARY})
target_compile_definitions(toposig PRIVATE
  TOPOSIG_DEFAULT_MESH="${PROJECT_SOURCE_DIR}/examples/data/hand.off")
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
