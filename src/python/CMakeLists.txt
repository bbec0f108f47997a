# The Python package `toposig`: the pybind11 module `_toposig` and the pure-Python layer,
# assembled in build/python/toposig, so that `PYTHONPATH=build/python` imports it from the build
# tree; `cmake --install` puts it in TOPOSIG_PYTHON_INSTALL_DIR.
pybind11_add_module(_toposig MODULE toposig_module.cpp)
target_link_libraries(_toposig PRIVATE toposig_io CGAL::Topological_signatures_3_XGBoost_support)
set(package_dir ${CMAKE_BINARY_DIR}/python/toposig)
set_target_properties(_toposig PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${package_dir})
configure_file(toposig/__init__.py ${package_dir}/__init__.py COPYONLY)

set(TOPOSIG_PYTHON_INSTALL_DIR "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages"
    CACHE STRING "Where cmake --install puts the Python package, relative to the prefix (Debian's layout)")
install(TARGETS _toposig LIBRARY DESTINATION ${TOPOSIG_PYTHON_INSTALL_DIR}/toposig)
install(FILES toposig/__init__.py DESTINATION ${TOPOSIG_PYTHON_INSTALL_DIR}/toposig)
