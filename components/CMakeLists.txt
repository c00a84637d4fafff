# The component library: one folder per family.
file(GLOB_RECURSE COMPONENT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(flexgraph_components SHARED ${COMPONENT_SOURCES})
add_library(flexgraph::components ALIAS flexgraph_components)
flexgraph_precompile_headers(flexgraph_components)
target_link_libraries(flexgraph_components PUBLIC flexgraph_framework)
target_link_libraries(flexgraph_components PRIVATE nlohmann_json::nlohmann_json)
# VTK XML meshes: tinyxml2 for the XML, zlib for vtkZLibDataCompressor blocks.
target_link_libraries(flexgraph_components PRIVATE tinyxml2::tinyxml2 ZLIB::ZLIB)
# Bullet's headers are included by components/contact/*.cpp only; its
# precision flag comes with the imported target.
target_link_libraries(flexgraph_components PRIVATE PkgConfig::BULLET)
set_target_properties(flexgraph_components PROPERTIES EXPORT_NAME components INSTALL_RPATH "$ORIGIN")
