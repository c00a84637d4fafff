#pragma once
/// Reads Gmsh meshes (.msh, ASCII formats 2.2 and 4.1, and the legacy format
/// 1 of $NOD and $ELM sections): nodes, and the
/// linear elements a FEM scene uses (lines, triangles, quads, tetrahedra,
/// hexahedra). Node tags are renumbered 0..n-1 in file order; elements keep
/// Gmsh's vertex order. Points (type 15) are skipped; any other element type
/// is an error, as are binary files. Errors are std::runtime_error with the
/// text "FILE:LINE: what".

#include <string>

#include "components/loader/LoadedMesh.h"

namespace flexgraph {

LoadedMesh readGmsh(const std::string& file);

} // namespace flexgraph
