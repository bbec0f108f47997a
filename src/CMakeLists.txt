add_executable(toposig
  toposig/main.cpp
  toposig/Command_line.cpp
  toposig/Output_file.cpp
  toposig/Mesh_io.cpp
  toposig/Diagram_io.cpp
  toposig/Array_writers.cpp
  toposig/Info_command.cpp
  toposig/Signature_commands.cpp
  toposig/Stability_commands.cpp)
target_link_libraries(toposig PRIVATE CGAL::Topological_signatures_3)
target_compile_definitions(toposig PRIVATE
  TOPOSIG_DEFAULT_MESH="${PROJECT_SOURCE_DIR}/examples/data/hand.off")
install(TARGETS toposig RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
