# The manual and reference: `cmake --build build --target doc` writes
# build/doc/html/index.html, and fails on any Doxygen warning; the test
# `doc_without_warnings` runs the same.  Doxygen is needed for neither the
# package nor the tool.
find_package(Doxygen QUIET)
if(NOT DOXYGEN_FOUND)
  message(STATUS "Doxygen not found: no doc target")
  return()
endif()
set(run_doxygen ${CMAKE_COMMAND} -DDOXYGEN=${DOXYGEN_EXECUTABLE} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                -P ${CMAKE_CURRENT_SOURCE_DIR}/run_doxygen.cmake)
add_custom_target(doc COMMAND ${run_doxygen} -DOUTPUT_DIR=${CMAKE_CURRENT_BINARY_DIR}
                  COMMENT "Doxygen: the manual and the reference" VERBATIM)
if(TOPOSIG_BUILD_TESTS)
  add_test(NAME doc_without_warnings COMMAND ${CMAKE_COMMAND} -DDOXYGEN=${DOXYGEN_EXECUTABLE}
           -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT_DIR=${CMAKE_CURRENT_BINARY_DIR}/test
           -P ${CMAKE_CURRENT_SOURCE_DIR}/run_doxygen.cmake)
endif()
