#pragma once
/// Reads VTK meshes, legacy or XML, told apart by their first bytes (SOFA's
/// scenes name XML files .vtk too).
///
/// Legacy files (.vtk, "# vtk DataFile"), ASCII or BINARY (big-endian), of
/// DATASET UNSTRUCTURED_GRID (POINTS, CELLS, CELL_TYPES) or POLYDATA
/// (POINTS, VERTICES, LINES, POLYGONS, TRIANGLE_STRIPS); POINT_DATA,
/// CELL_DATA and FIELD sections after them are not read.
///
/// XML files (VtkXmlReader.h): UnstructuredGrid (.vtu) and PolyData (.vtp).
///
/// Cells of the linear types of VtkCells.h become elements. Errors are
/// std::runtime_error with the text "FILE:LINE: what", or "FILE: byte N: what"
/// inside binary data.

#include <string>

#include "components/loader/LoadedMesh.h"

namespace flexgraph {

/// A legacy or an XML VTK file, by its content.
LoadedMesh readVtk(const std::string& file);

/// A legacy VTK file.
LoadedMesh readLegacyVtk(const std::string& file);

} // namespace flexgraph
