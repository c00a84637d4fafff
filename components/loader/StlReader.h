#pragma once
/// Reads STL meshes (.stl), ASCII ("solid ... facet normal ... outer loop
/// vertex x y z ...") and binary (80-byte header, uint32 facet count, 50 bytes
/// a facet, little-endian float32). A file is binary when its size is exactly
/// 84 + 50 n for the count n it declares and it does not read as ASCII text
/// ("solid" then "facet" or "endsolid"). As SOFA's MeshSTLLoader does, the
/// corners are merged into points: corners with identical coordinates are
/// one point, numbered in order of first appearance; a facet whose corners
/// merge into fewer than 3 points is dropped (counted in `warnings`). The
/// facet normals are not per point and are not returned. Errors are
/// std::runtime_error "FILE:LINE: what", or "FILE: byte N: what" for binary files.

#include <string>

#include "components/loader/LoadedMesh.h"

namespace flexgraph {

LoadedMesh readStl(const std::string& file);

} // namespace flexgraph
