#pragma once
/// Reads VTK's XML meshes: UnstructuredGrid (.vtu: Points, Cells with
/// connectivity, offsets and types) and PolyData (.vtp: Points, Verts,
/// Lines, Strips, Polys), every Piece, with the point normals and texture
/// coordinates of PointData when it names them (Normals="...",
/// TCoords="...") or has arrays called Normals or TCoords. DataArrays may be
/// ascii, binary (base64, with VTK's UInt32 or UInt64 header_type) or
/// appended (AppendedData, raw after its '_' marker, or base64), in either
/// byte_order, and compressed with vtkZLibDataCompressor (zlib blocks). What
/// a block decompresses to is bounded by zlib's largest ratio (1032:1) times
/// its compressed size, so by the file's size. Errors are std::runtime_error
/// "FILE:LINE: what", LINE being the XML element's.

#include <string>

#include "components/loader/LoadedMesh.h"

namespace flexgraph {

LoadedMesh readVtkXml(const std::string& file);

} // namespace flexgraph
