#pragma once
/// Reads legacy VTK files (.vtk, ASCII, DATASET UNSTRUCTURED_GRID): the
/// POINTS, and the CELLS of linear types (3 line, 5 triangle, 9 quad,
/// 10 tetrahedron, 12 hexahedron; 1 vertex is skipped). Other cell types,
/// other datasets and binary files are errors; POINT_DATA, CELL_DATA and
/// FIELD sections after the cells are ignored. Errors are std::runtime_error
/// with the text "FILE:LINE: what".

#include <string>

#include "components/loader/LoadedMesh.h"

namespace flexgraph {

LoadedMesh readLegacyVtk(const std::string& file);

} // namespace flexgraph
