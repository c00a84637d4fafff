#pragma once
/// Reads OFF meshes (.off): an "OFF" line, "vertices faces edges" counts,
/// one "x y z" line a vertex, one "n i1 ... in [colour]" line a face, '#'
/// comments. As SOFA's MeshOffLoader, faces of 3 vertices are triangles and of
/// 4 quads; SOFA skips larger faces without a word, here they are an error.
/// Counts must match the lines, indices must be in range. Errors are
/// std::runtime_error "FILE:LINE: what".

#include <string>

#include "components/loader/LoadedMesh.h"

namespace flexgraph {

LoadedMesh readOff(const std::string& file);

} // namespace flexgraph
