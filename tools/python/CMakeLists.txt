# The Python module: build/<preset>/python/flexgraph/ holds the pure-Python
# package (tools/python/flexgraph) and the extension _flexgraph, so that
# PYTHONPATH=build/release/python imports it from the build tree; `cmake
# --install` puts the package where Debian's python3 finds it
# (FLEXGRAPH_PYTHON_INSTALL_DIR). docs/python.md.
set(FLEXGRAPH_PYTHON_PACKAGE_DIR ${CMAKE_BINARY_DIR}/python/flexgraph)

pybind11_add_module(_flexgraph NO_EXTRAS
  bindings/Module.cpp bindings/Scene.cpp bindings/Errors.cpp bindings/FieldValues.cpp bindings/Graph.cpp
  bindings/SimulationBindings.cpp bindings/PythonController.cpp
  bindings/PlanAndRender.cpp)
target_link_libraries(_flexgraph PRIVATE flexgraph_components)
target_include_directories(_flexgraph PRIVATE ${FLEXGRAPH_ROOT})
set_target_properties(_flexgraph PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${FLEXGRAPH_PYTHON_PACKAGE_DIR})

file(GLOB package_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/flexgraph/*.py)
foreach(f ${package_files})
  get_filename_component(name ${f} NAME)
  configure_file(${f} ${FLEXGRAPH_PYTHON_PACKAGE_DIR}/${name} COPYONLY)
endforeach()

set(FLEXGRAPH_PYTHON_INSTALL_DIR "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages"
    CACHE PATH "where cmake --install puts the flexgraph Python package (relative to the prefix)")
file(RELATIVE_PATH libs_from_package ${CMAKE_INSTALL_PREFIX}/${FLEXGRAPH_PYTHON_INSTALL_DIR}/flexgraph
     ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR})
set_target_properties(_flexgraph PROPERTIES INSTALL_RPATH "$ORIGIN/${libs_from_package}")
install(TARGETS _flexgraph LIBRARY DESTINATION ${FLEXGRAPH_PYTHON_INSTALL_DIR}/flexgraph)
install(FILES ${package_files} DESTINATION ${FLEXGRAPH_PYTHON_INSTALL_DIR}/flexgraph)
