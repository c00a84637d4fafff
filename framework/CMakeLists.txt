# The core library: scene graph, Data, links, factory, loader, mechanical
# system, solvers, simulation.
file(GLOB_RECURSE FRAMEWORK_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(flexgraph_framework SHARED ${FRAMEWORK_SOURCES})
add_library(flexgraph::framework ALIAS flexgraph_framework)
flexgraph_precompile_headers(flexgraph_framework)
target_include_directories(flexgraph_framework PUBLIC $<BUILD_INTERFACE:${FLEXGRAPH_ROOT}>)
target_link_libraries(flexgraph_framework
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json # ResultReporter.h
  PRIVATE tinyxml2::tinyxml2 Cholmod::Cholmod Metis::Metis PkgConfig::OSMESA PkgConfig::PNG
  Freetype::Freetype)
target_compile_definitions(flexgraph_framework PUBLIC FLEXGRAPH_VERSION="${PROJECT_VERSION}")
target_compile_definitions(flexgraph_framework PRIVATE FLEXGRAPH_FONT_FILE="${FLEXGRAPH_FONT_FILE}")
# Installed headers live under <prefix>/include/flexgraph/framework/...: the same
# "framework/core/X.h" spelling works in and out of the tree.
target_include_directories(flexgraph_framework PUBLIC $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/flexgraph>)
target_link_libraries(flexgraph_framework PRIVATE ${CMAKE_DL_LIBS}) # PluginLoader
set_target_properties(flexgraph_framework PROPERTIES EXPORT_NAME framework INSTALL_RPATH "$ORIGIN")
