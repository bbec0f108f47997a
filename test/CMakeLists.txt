# Tests: a few Boost.Test executables (each CGAL translation unit is costly),
# the command line's behaviour and error paths, the independent GUDHI + SciPy
# oracle, and a project that uses the installed package through find_package.

find_package(Boost 1.70 REQUIRED COMPONENTS unit_test_framework)

set(TOPOSIG_TEST_DATA ${CMAKE_CURRENT_SOURCE_DIR}/data)
set(TOPOSIG_EXAMPLE_DATA ${PROJECT_SOURCE_DIR}/examples/data)

function(toposig_add_test_executable name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE CGAL::Topological_signatures_3)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/common)
  target_compile_definitions(${name} PRIVATE
    TOPOSIG_TEST_DATA="${TOPOSIG_TEST_DATA}" TOPOSIG_EXAMPLE_DATA="${TOPOSIG_EXAMPLE_DATA}")
  add_test(NAME ${name} COMMAND ${name} --log_level=message)
endfunction()

toposig_add_test_executable(test_persistence persistence/test_persistence.cpp persistence/test_bottleneck.cpp)
# test_mesh_signatures also holds the command line's mesh builder against CGAL's.
toposig_add_test_executable(test_mesh_signatures meshes/test_mesh_signatures.cpp meshes/test_mesh_builder.cpp)
target_link_libraries(test_mesh_signatures PRIVATE toposig_io)
toposig_add_test_executable(test_segmentation segmentation/test_segmentation.cpp segmentation/test_face_labeling.cpp)
target_link_libraries(test_segmentation PRIVATE CGAL::Topological_signatures_3_XGBoost_support)
toposig_add_test_executable(test_matching matching/test_matching.cpp)

# toposig_find_python(VARIABLE MODULE...): the first python3 that imports the modules, or "".
# Debian's python3 has them (python3-pytest, python3-gudhi, ...); another python3 on the PATH
# (pyenv, a venv) may not, so each candidate is tried.
find_package(Python3 COMPONENTS Interpreter QUIET)
function(toposig_find_python variable)
  list(JOIN ARGN ", " modules)
  set(found "")
  foreach(candidate /usr/bin/python3 ${Python3_EXECUTABLE})
    if(NOT found AND EXISTS ${candidate})
      execute_process(COMMAND ${candidate} -c "import ${modules}" RESULT_VARIABLE missing OUTPUT_QUIET ERROR_QUIET)
      if(NOT missing)
        set(found ${candidate})
      endif()
    endif()
  endforeach()
  set(${variable} "${found}" PARENT_SCOPE)
endfunction()

# The CLI cases (test/cli) and the sanitized runs below: pytest, and numpy for their checkers.
toposig_find_python(TOPOSIG_TEST_PYTHON pytest numpy)
add_subdirectory(cli)

# Each public header compiles on its own (it includes what it uses), so that
# a user can include any of them first: one translation unit per header, built
# by the test (not by default; about 10 s of CPU a header, and with ccache only
# the changed ones cost).  The internal headers, which users do not include
# (among them the X-macro list of parameters.h), are left out.
file(GLOB_RECURSE TOPOSIG_HEADERS RELATIVE ${PROJECT_SOURCE_DIR}/include CONFIGURE_DEPENDS
     ${PROJECT_SOURCE_DIR}/include/CGAL/*.h)
list(FILTER TOPOSIG_HEADERS EXCLUDE REGEX "/internal/")
set(TOPOSIG_HEADER_UNITS)
foreach(header ${TOPOSIG_HEADERS})
  string(MAKE_C_IDENTIFIER ${header} unit)
  set(unit ${CMAKE_CURRENT_BINARY_DIR}/headers/${unit}.cpp)
  file(GENERATE OUTPUT ${unit} CONTENT "#include <${header}>\n") # rewritten only when it changes
  list(APPEND TOPOSIG_HEADER_UNITS ${unit})
endforeach()
set_source_files_properties(${TOPOSIG_HEADER_UNITS} PROPERTIES GENERATED TRUE)
add_library(toposig_header_check OBJECT EXCLUDE_FROM_ALL ${TOPOSIG_HEADER_UNITS})
target_link_libraries(toposig_header_check PRIVATE CGAL::Topological_signatures_3)
# Only whether they compile matters: no optimisation, no debug information.
target_compile_options(toposig_header_check PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-O0 -g0>)
add_test(NAME headers_self_contained
         COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target toposig_header_check -j 2)

# The independent oracle: GUDHI's persistence on SciPy's Dijkstra distances.
option(TOPOSIG_REQUIRE_ORACLE "Fail the tests when GUDHI and SciPy are missing" ON)
toposig_find_python(TOPOSIG_ORACLE_PYTHON gudhi scipy numpy)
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

# The Python package against the tool's outputs and independent oracles (test/python).
if(TOPOSIG_PYTHON)
  add_test(NAME python_module
           COMMAND ${Python3_EXECUTABLE} -B -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(python_module PROPERTIES ENVIRONMENT
    "PYTHONPATH=${CMAKE_BINARY_DIR}/python;TOPOSIG_TOOL=$<TARGET_FILE:toposig>;TOPOSIG_DATA=${TOPOSIG_TEST_DATA}")
endif()

# The page of `toposig view` in Debian's chromium and firefox-esr, driven by
# puppeteer-core (installed by `npm ci` in test/browser: see .ci/setup).
if(TOPOSIG_THREE_JS AND TOPOSIG_ORBIT_CONTROLS_JS)
  set(browser_environment TOPOSIG_TOOL=$<TARGET_FILE:toposig> TOPOSIG_EXAMPLE_DATA=${TOPOSIG_EXAMPLE_DATA}
      TOPOSIG_TEST_CLI=${CMAKE_CURRENT_SOURCE_DIR}/cli TOPOSIG_TEST_PYTHON=${TOPOSIG_TEST_PYTHON}
      TOPOSIG_BROWSER_WORK=${CMAKE_CURRENT_BINARY_DIR}/browser)
  add_test(NAME browser_view COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/browser/run.sh view.test.mjs)
  set_tests_properties(browser_view PROPERTIES TIMEOUT 900 ENVIRONMENT "${browser_environment}")
  # The page's size and speed on the largest mesh at hand (the armadillo of the
  # shared data when present): reported, failing only on a page that does not work.
  add_test(NAME browser_view_benchmark COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/browser/run.sh view_benchmark.mjs)
  set_tests_properties(browser_view_benchmark PROPERTIES TIMEOUT 900 ENVIRONMENT "${browser_environment}")
else()
  add_test(NAME browser_view COMMAND bash -c
    "echo 'toposig was built without three.js, so it writes no page to test (Debian: libjs-three)'; exit 1")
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

# The bad-input corpus and a few good runs through a toposig built with
# AddressSanitizer and UndefinedBehaviorSanitizer: the table `sanitized` of
# test/cli/cases, every bad file a clear message and a failure with no sanitizer
# report (a report aborts, which the runner counts as a crash).
option(TOPOSIG_SANITIZER_TESTS "Run the CLI corpus through an ASan/UBSan build of toposig" ON)
if(TOPOSIG_SANITIZER_TESTS)
  set(TOPOSIG_SANITIZED_DIR ${CMAKE_BINARY_DIR}/sanitized)
  add_test(NAME sanitizer_build
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/build_variant.sh ${PROJECT_SOURCE_DIR} ${TOPOSIG_SANITIZED_DIR} toposig
            -DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS=-fsanitize=address,undefined -fno-omit-frame-pointer"
            -DTOPOSIG_BUILD_TESTS=OFF -DTOPOSIG_BUILD_EXAMPLES=OFF -DTOPOSIG_BUILD_PYTHON=OFF
            -DCMAKE_CXX_COMPILER_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER})
  set_tests_properties(sanitizer_build PROPERTIES FIXTURES_SETUP sanitized_toposig TIMEOUT 3600)
  set(UBSAN_SUPPRESSIONS ${CMAKE_CURRENT_SOURCE_DIR}/sanitizer_suppressions.txt)
  toposig_add_cli_cases(sanitized TOPOSIG_SANITIZED_TOOL=${TOPOSIG_SANITIZED_DIR}/src/toposig
    "ASAN_OPTIONS=abort_on_error=1:detect_leaks=1"
    "UBSAN_OPTIONS=halt_on_error=1:abort_on_error=1:print_stacktrace=1:suppressions=${UBSAN_SUPPRESSIONS}")
  set_tests_properties(${TOPOSIG_CLI_TESTS} PROPERTIES FIXTURES_REQUIRED sanitized_toposig)
endif()

# Short libFuzzer runs of the mesh readers (and the signature of what they
# accept), and of the other readers (models, labels, vertex indices, diagrams,
# NPY), from the test files they read, hostile and good: no crash, no sanitizer
# report, no hang.  Needs clang with its fuzzer runtime (Debian: clang,
# libclang-rt-dev).
find_program(TOPOSIG_CLANGXX NAMES clang++ clang++-14)
option(TOPOSIG_FUZZ_TESTS "Build the libFuzzer targets with clang and run them briefly" ON)
if(TOPOSIG_FUZZ_TESTS AND TOPOSIG_CLANGXX)
  set(TOPOSIG_FUZZ_DIR ${CMAKE_BINARY_DIR}/fuzz)
  add_test(NAME fuzz_build
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/build_variant.sh ${PROJECT_SOURCE_DIR} ${TOPOSIG_FUZZ_DIR} fuzzers
            -DCMAKE_CXX_COMPILER=${TOPOSIG_CLANGXX} -DCMAKE_BUILD_TYPE=RelWithDebInfo
            -DTOPOSIG_BUILD_FUZZER=ON -DTOPOSIG_BUILD_TESTS=OFF -DTOPOSIG_BUILD_EXAMPLES=OFF
            -DCMAKE_CXX_COMPILER_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER})
  set_tests_properties(fuzz_build PROPERTIES FIXTURES_SETUP fuzzer TIMEOUT 3600)
  add_test(NAME fuzz_mesh_readers
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/run_fuzzer.sh ${TOPOSIG_FUZZ_DIR}/test/fuzz/fuzz_mesh_reader
            ${TOPOSIG_FUZZ_DIR} ${TOPOSIG_TEST_DATA} 60)
  add_test(NAME fuzz_text_readers
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/run_fuzzer.sh ${TOPOSIG_FUZZ_DIR}/test/fuzz/fuzz_text_readers
            ${TOPOSIG_FUZZ_DIR} ${TOPOSIG_TEST_DATA} 30)
  set_tests_properties(fuzz_mesh_readers fuzz_text_readers PROPERTIES FIXTURES_REQUIRED fuzzer TIMEOUT 300
                       ENVIRONMENT "ASAN_OPTIONS=detect_leaks=1")
elseif(TOPOSIG_FUZZ_TESTS)
  message(STATUS "clang++ not found: the fuzz tests are left out (Debian: clang, libclang-rt-dev)")
endif()
