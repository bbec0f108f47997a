# Tests: a few Boost.Test executables (each CGAL translation unit is costly),
# the command line's behaviour and error paths, the independent GUDHI + SciPy
# oracle, and a project that uses the installed package through find_package.

find_package(Boost 1.70 REQUIRED COMPONENTS unit_test_framework)

set(TOPOSIG_TEST_DATA ${CMAKE_CURRENT_SOURCE_DIR}/data)
set(TOPOSIG_EXAMPLE_DATA ${PROJECT_SOURCE_DIR}/examples/data)

function(toposig_add_test_executable name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE CGAL::Topological_signatures_3)
  target_compile_definitions(${name} PRIVATE
    TOPOSIG_TEST_DATA="${TOPOSIG_TEST_DATA}" TOPOSIG_EXAMPLE_DATA="${TOPOSIG_EXAMPLE_DATA}")
  add_test(NAME ${name} COMMAND ${name} --log_level=message)
endfunction()

toposig_add_test_executable(test_persistence persistence/test_persistence.cpp persistence/test_bottleneck.cpp)
toposig_add_test_executable(test_mesh_signatures meshes/test_mesh_signatures.cpp)

add_subdirectory(cli)

# The independent oracle: GUDHI's persistence on SciPy's Dijkstra distances.
# Debian's python3 has them (python3-gudhi, python3-scipy); another python3 on
# the PATH (pyenv, a venv) may not, so each candidate is tried.
option(TOPOSIG_REQUIRE_ORACLE "Fail the tests when GUDHI and SciPy are missing" ON)
find_package(Python3 COMPONENTS Interpreter QUIET)
set(TOPOSIG_ORACLE_PYTHON "")
foreach(candidate /usr/bin/python3 ${Python3_EXECUTABLE})
  if(NOT TOPOSIG_ORACLE_PYTHON AND EXISTS ${candidate})
    execute_process(COMMAND ${candidate} -c "import gudhi, scipy, numpy"
                    RESULT_VARIABLE missing OUTPUT_QUIET ERROR_QUIET)
    if(NOT missing)
      set(TOPOSIG_ORACLE_PYTHON ${candidate})
    endif()
  endif()
endforeach()
if(TOPOSIG_ORACLE_PYTHON)
  add_test(NAME oracle_gudhi_scipy
    COMMAND ${TOPOSIG_ORACLE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/oracle/gudhi_oracle.py $<TARGET_FILE:toposig>
            ${TOPOSIG_EXAMPLE_DATA}/hand.off ${TOPOSIG_TEST_DATA}/knot.off ${TOPOSIG_TEST_DATA}/elephant.off
            ${TOPOSIG_TEST_DATA}/bunny.off ${TOPOSIG_TEST_DATA}/mesh_with_border.off --vertices 25)
elseif(TOPOSIG_REQUIRE_ORACLE)
  add_test(NAME oracle_gudhi_scipy COMMAND bash -c
    "echo 'no python3 with gudhi, scipy and numpy: apt-get install python3-gudhi python3-scipy, or configure with -DTOPOSIG_REQUIRE_ORACLE=OFF'; exit 1")
else()
  message(STATUS "python3 with gudhi, scipy and numpy not found: the oracle test is left out")
endif()

# Install into the build tree, then build an example against the installed package.
set(TOPOSIG_TEST_PREFIX ${CMAKE_BINARY_DIR}/test_install)
add_test(NAME install_package
  COMMAND ${CMAKE_COMMAND} --install ${CMAKE_BINARY_DIR} --prefix ${TOPOSIG_TEST_PREFIX})
set_tests_properties(install_package PROPERTIES FIXTURES_SETUP installed_package)
add_test(NAME find_package_consumer
  COMMAND ${CMAKE_CTEST_COMMAND} --build-and-test
          ${PROJECT_SOURCE_DIR}/examples/find_package ${CMAKE_BINARY_DIR}/find_package_consumer
          --build-generator ${CMAKE_GENERATOR}
          --build-options -DCMAKE_PREFIX_PATH=${TOPOSIG_TEST_PREFIX} -DCMAKE_BUILD_TYPE=Release
                          -DCMAKE_CXX_COMPILER_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}
          --test-command signatures_on_mesh ${TOPOSIG_EXAMPLE_DATA}/hand.off)
set_tests_properties(find_package_consumer PROPERTIES FIXTURES_REQUIRED installed_package)
