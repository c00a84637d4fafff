#pragma once
/// VTK's linear cell types as a LoadedMesh's elements, for the legacy and XML
/// VTK readers: 1 vertex and 2 poly-vertex (skipped), 3 line, 4 polyline
/// (its segments as edges), 5 triangle, 6 triangle strip (its triangles,
/// alternate ones reversed so that all face the same way), 7 polygon (a
/// triangle, a quad, or a fan of triangles), 9 quad, 10 tetrahedron,
/// 12 hexahedron. Other types (quadratic cells, pixels, voxels, wedges,
/// pyramids) are refused.

#include <span>
#include <string>

#include "components/loader/LoadedMesh.h"

namespace flexgraph {

/// Adds cell `cell` of VTK type `type`; `line` is kept for tetrahedra's messages. Returns what is
/// wrong (an unsupported type, a vertex count the type cannot have), or "" when the cell was added.
std::string addVtkCell(LoadedMesh& mesh, long type, std::span<const Index> v, std::size_t cell, int line);

} // namespace flexgraph
