# cmake -DDOXYGEN=... -DSOURCE_DIR=... -DOUTPUT_DIR=... -P run_doxygen.cmake
# Runs Doxygen on doc/Topological_signatures_3/Doxyfile, writing into
# OUTPUT_DIR, with the warnings about incomplete documentation on; fails, with
# the warnings, if there is any.
file(READ ${SOURCE_DIR}/doc/Topological_signatures_3/Doxyfile config)
file(MAKE_DIRECTORY ${OUTPUT_DIR})
set(warnings ${OUTPUT_DIR}/doxygen_warnings.txt)
file(REMOVE ${warnings})
string(APPEND config "\nOUTPUT_DIRECTORY = \"${OUTPUT_DIR}\"\nWARN_LOGFILE = \"${warnings}\"\n"
       "WARN_IF_INCOMPLETE_DOC = YES\nWARN_NO_PARAMDOC = YES\n")
file(WRITE ${OUTPUT_DIR}/Doxyfile "${config}")
execute_process(COMMAND ${DOXYGEN} ${OUTPUT_DIR}/Doxyfile WORKING_DIRECTORY ${SOURCE_DIR}
                RESULT_VARIABLE status OUTPUT_QUIET)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "doxygen failed (status ${status})")
endif()
file(READ ${warnings} text)
if(NOT text STREQUAL "")
  message(FATAL_ERROR "Doxygen warnings:\n${text}")
endif()
message(STATUS "Documentation without warnings: ${OUTPUT_DIR}/html/index.html")
