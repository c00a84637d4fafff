#pragma once
/// Reads a mesh file with the reader its extension names (case-insensitive):
/// .obj (ObjReader.h, one point per position, quads kept), .off (OffReader.h), .stl
/// (StlReader.h), .msh (GmshReader.h), .vtk, .vtu, .vtp (VtkReader.h). For
/// components that read a mesh without a loader, as SOFA's MeshTopology
/// does with its filename. Errors are std::runtime_error "FILE:LINE: what".

#include <string>

#include "components/loader/LoadedMesh.h"

namespace flexgraph {

LoadedMesh readMeshFile(const std::string& file);

} // namespace flexgraph
