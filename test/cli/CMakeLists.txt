# The command line: its outputs, and a clear message with the documented exit status on every
# error path.  The cases are the rows of the tables in cases/ (see test/README.md), run by pytest
# through test_cli.py: one ctest test per row, so that ctest -j runs them in parallel.

# Editing a table registers its rows again at the next build.
file(GLOB TOPOSIG_CLI_TABLE_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.py
     ${CMAKE_CURRENT_SOURCE_DIR}/cases/*.py ${TOPOSIG_TEST_DATA}/bad/*)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${TOPOSIG_CLI_TABLE_FILES})

# toposig_add_cli_cases(TABLE [VARIABLE=VALUE...]): one ctest test TABLE_NAME per row NAME of the
# table TABLE that this build can run (the render cases need cairo, the view cases three.js, the MPI cases mpirun), with the row's timeout and
# the environment given (the tool to test among it); sets TOPOSIG_CLI_TESTS to their names.
function(toposig_add_cli_cases table)
  set(runner ${PROJECT_SOURCE_DIR}/test/cli/test_cli.py)
  if(NOT TOPOSIG_TEST_PYTHON)
    add_test(NAME ${table}_cases COMMAND bash -c
      "echo 'no python3 with pytest and numpy: apt-get install python3-pytest python3-numpy'; exit 1")
    set(TOPOSIG_CLI_TESTS ${table}_cases PARENT_SCOPE)
    return()
  endif()
  if(TARGET PkgConfig::CAIRO)
    set(with_cairo 1)
  else()
    set(with_cairo 0)
  endif()
  if(TOPOSIG_THREE_JS AND TOPOSIG_ORBIT_CONTROLS_JS)
    set(with_three 1)
  else()
    set(with_three 0)
  endif()
  find_program(TOPOSIG_MPIRUN mpirun)
  if(TOPOSIG_MPI_BUILT AND TOPOSIG_MPIRUN)
    set(with_mpi 1)
  else()
    set(with_mpi 0)
  endif()
  set(environment TOPOSIG_TEST_DATA=${TOPOSIG_TEST_DATA} TOPOSIG_EXAMPLE_DATA=${TOPOSIG_EXAMPLE_DATA}
      TOPOSIG_WITH_CAIRO=${with_cairo} TOPOSIG_WITH_THREE=${with_three} TOPOSIG_WITH_MPI=${with_mpi}
      PYTHONDONTWRITEBYTECODE=1)
  execute_process(COMMAND ${CMAKE_COMMAND} -E env ${environment} ${TOPOSIG_TEST_PYTHON} ${runner}
                          --list ${table}
                  OUTPUT_VARIABLE listing ERROR_VARIABLE errors RESULT_VARIABLE failed)
  if(failed)
    message(FATAL_ERROR "test_cli.py --list ${table} failed:\n${errors}")
  endif()
  string(REGEX MATCHALL "[^\n]+" rows "${listing}")
  file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/cases)
  set(tests)
  foreach(row ${rows})
    string(REPLACE " " ";" row "${row}")
    list(GET row 0 name)
    list(GET row 1 timeout)
    # Each run in its own folder of the build tree (--basetemp empties it first); no cache in the sources.
    add_test(NAME ${table}_${name}
             COMMAND ${TOPOSIG_TEST_PYTHON} -B -m pytest -q -p no:cacheprovider
                     --basetemp=${CMAKE_CURRENT_BINARY_DIR}/cases/${table}_${name}
                     "${runner}::test_${table}[${name}]")
    # The runner stops the case at its timeout and says which command hung; ctest's, a little
    # later, covers the start of pytest.
    math(EXPR timeout "${timeout} + 10")
    set_tests_properties(${table}_${name} PROPERTIES TIMEOUT ${timeout} ENVIRONMENT "${environment};${ARGN}")
    list(APPEND tests ${table}_${name})
  endforeach()
  set(TOPOSIG_CLI_TESTS ${tests} PARENT_SCOPE)
endfunction()

toposig_add_cli_cases(cli TOPOSIG_TOOL=$<TARGET_FILE:toposig>)
