cmake_minimum_required(VERSION 3.16)
project(Topological_signatures_3 VERSION 1.0.0 LANGUAGES CXX
        DESCRIPTION "Stable topological signatures for points on 3D shapes, on CGAL")

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# One CGAL translation unit takes about a minute: cache what can be cached.
find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

option(TOPOSIG_BUILD_TESTS "Build the tests" ON)
option(TOPOSIG_BUILD_EXAMPLES "Build the examples" ON)
option(TOPOSIG_BUILD_FUZZER "Build the libFuzzer target of the mesh readers (clang)" OFF)
option(TOPOSIG_BUILD_PYTHON "Build the Python package toposig when pybind11 is found" ON)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

find_package(CGAL 5.5 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
include(CGAL_Eigen3_support)
find_package(Boost 1.70 REQUIRED)
# Spectra (header-only, Debian: libspectra-dev): the sparse eigensolver of the
# Laplace-Beltrami basis for shape matching.
find_path(SPECTRA_INCLUDE_DIR Spectra/SymGEigsShiftSolver.h)
if(NOT SPECTRA_INCLUDE_DIR)
  message(FATAL_ERROR "Spectra not found (Debian: libspectra-dev)")
endif()
# TBB runs the base vertices in parallel (CGAL::Parallel_tag); optional.
find_package(TBB QUIET)
include(CGAL_TBB_support)

# The package itself: header-only, like CGAL.
add_library(Topological_signatures_3 INTERFACE)
add_library(CGAL::Topological_signatures_3 ALIAS Topological_signatures_3)
target_include_directories(Topological_signatures_3 INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(Topological_signatures_3 INTERFACE CGAL::CGAL CGAL::Eigen3_support Boost::boost)
target_include_directories(Topological_signatures_3 SYSTEM INTERFACE $<BUILD_INTERFACE:${SPECTRA_INCLUDE_DIR}>)
target_compile_features(Topological_signatures_3 INTERFACE cxx_std_17)
if(TARGET CGAL::TBB_support)
  target_link_libraries(Topological_signatures_3 INTERFACE CGAL::TBB_support)
  set(TOPOSIG_WITH_TBB ON)
else()
  set(TOPOSIG_WITH_TBB OFF)
  message(STATUS "TBB not found: the base vertices run on one thread (Debian: libtbb-dev)")
endif()

# XGBoost (Debian libxgboost-dev), the classifier of face labeling
# (Segmentation/face_labeling.h): a program that trains or labels links
# CGAL::Topological_signatures_3_XGBoost_support, as CGAL's Eigen3_support.
# Found by hand: Debian's XGBoost CMake package names an `xgboost` program that
# the -dev package does not install, and fails.
find_path(XGBOOST_INCLUDE_DIR xgboost/c_api.h)
find_library(XGBOOST_LIBRARY xgboost)
if(NOT XGBOOST_INCLUDE_DIR OR NOT XGBOOST_LIBRARY)
  message(FATAL_ERROR "XGBoost not found: face labeling needs it (Debian: apt-get install libxgboost-dev)")
endif()
add_library(Topological_signatures_3_XGBoost_support INTERFACE)
add_library(CGAL::Topological_signatures_3_XGBoost_support ALIAS Topological_signatures_3_XGBoost_support)
target_include_directories(Topological_signatures_3_XGBoost_support SYSTEM INTERFACE ${XGBOOST_INCLUDE_DIR})
target_link_libraries(Topological_signatures_3_XGBoost_support INTERFACE Topological_signatures_3 ${XGBOOST_LIBRARY})

set(TOPOSIG_DATA_INSTALL_DIR "${CMAKE_INSTALL_DATADIR}/Topological_signatures_3")
set(TOPOSIG_CMAKE_INSTALL_DIR "${CMAKE_INSTALL_LIBDIR}/cmake/Topological_signatures_3")

if(TOPOSIG_BUILD_TESTS)
  enable_testing() # before the examples: some of them are run as tests
endif()
if(TOPOSIG_BUILD_FUZZER)
  # Everything the fuzzers link is instrumented, the tool's static libraries too.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined)
endif()
# The Python package, against Debian's python3 (the python3 first on PATH may be
# another interpreter, without NumPy); -DPython3_EXECUTABLE=... chooses another.
if(TOPOSIG_BUILD_PYTHON AND NOT TOPOSIG_BUILD_FUZZER)
  if(NOT Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python3 COMPONENTS Interpreter Development.Module)
  if(Python3_FOUND)
    find_package(pybind11 CONFIG QUIET)
  endif()
  if(Python3_FOUND AND pybind11_FOUND)
    message(STATUS "Python package toposig: built for ${Python3_EXECUTABLE} (Python ${Python3_VERSION}), "
                   "pybind11 ${pybind11_VERSION}")
    set(TOPOSIG_PYTHON ON)
  else()
    message(STATUS "Python package toposig: not built (needs python3-dev and pybind11-dev)")
    set(TOPOSIG_PYTHON OFF)
  endif()
endif()
add_subdirectory(src)
if(TOPOSIG_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(TOPOSIG_BUILD_TESTS)
  add_subdirectory(test)
endif()
add_subdirectory(doc)
if(TOPOSIG_BUILD_FUZZER)
  add_subdirectory(test/fuzz)
endif()

# Installation: headers, the tool, the default mesh, and a CMake package so
# that `find_package(Topological_signatures_3)` works from another project.
install(DIRECTORY include/CGAL DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES examples/data/hand.off DESTINATION ${TOPOSIG_DATA_INSTALL_DIR})
install(TARGETS Topological_signatures_3 Topological_signatures_3_XGBoost_support EXPORT Topological_signatures_3Targets)
install(EXPORT Topological_signatures_3Targets NAMESPACE CGAL:: DESTINATION ${TOPOSIG_CMAKE_INSTALL_DIR})
configure_package_config_file(cmake/Topological_signatures_3Config.cmake.in
  ${PROJECT_BINARY_DIR}/Topological_signatures_3Config.cmake
  INSTALL_DESTINATION ${TOPOSIG_CMAKE_INSTALL_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/Topological_signatures_3ConfigVersion.cmake
  COMPATIBILITY SameMajorVersion ARCH_INDEPENDENT)
install(FILES ${PROJECT_BINARY_DIR}/Topological_signatures_3Config.cmake
              ${PROJECT_BINARY_DIR}/Topological_signatures_3ConfigVersion.cmake
        DESTINATION ${TOPOSIG_CMAKE_INSTALL_DIR})
