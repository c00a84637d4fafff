#pragma once
/// Reads Wavefront OBJ meshes (.obj) as SOFA's MeshOBJLoader does: the
/// positions (v), normals (vn), texture coordinates (vt), faces (f) and lines
/// (l), with the group (g) and material (usemtl) each element is declared
/// under. A face of 4 vertices is a quad unless `triangulate`; larger faces
/// are split in a fan (0 j-1 j); a 2-vertex face and each segment of a line
/// are edges (smaller index first). Without `handleSeams`, the points are the
/// file's positions in file order, each with the sum of its corners' normals
/// (normalised) and its first corner's texture coordinate. With it, a point
/// is made for each distinct (position, texcoord, normal) a corner uses, in
/// position order, so that seams keep their normals and texture coordinates
/// (positions no face uses are dropped, as SOFA drops them). Negative
/// (relative) indices are resolved; index 0, an index out of range, a bad
/// number, free-form geometry and unknown statements are errors, as
/// std::runtime_error "FILE:LINE: what". Material libraries (mtllib) are
/// not read: materials are a visual model's.

#include <string>

#include "components/loader/LoadedMesh.h"

namespace flexgraph {

struct ObjOptions {
    bool triangulate = false;
    bool handleSeams = false;
};

LoadedMesh readObj(const std::string& file, const ObjOptions& options);

} // namespace flexgraph
