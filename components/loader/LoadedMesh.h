#pragma once
/// The points and linear elements a mesh file holds, as the mesh readers
/// (GmshReader.h, VtkReader.h, ObjReader.h, StlReader.h) return them. Point
/// indices are 0-based.

#include <string>
#include <vector>

#include "components/loader/PrimitiveGroup.h"
#include "framework/math/Types.h"

namespace flexgraph {

struct LoadedMesh {
    std::vector<Vec3> points;
    std::vector<Vec3> normals;   ///< per point, or empty
    std::vector<Vec2> texcoords; ///< per point, or empty
    /// Per point, the index of the file position it copies (OBJ with
    /// handleSeams: SOFA's vertPosIdx); empty when the points are the positions.
    std::vector<Index> positionIndices;
    std::vector<Edge> edges;
    std::vector<Triangle> triangles;
    std::vector<Quad> quads;
    std::vector<Tetrahedron> tetrahedra;
    std::vector<Hexahedron> hexahedra;
    std::vector<int> tetrahedronLines; ///< the file line of each tetrahedron, for messages
    std::vector<PrimitiveGroup> edgeGroups, triangleGroups, quadGroups; ///< OBJ groups, or empty
    std::vector<std::string> warnings; ///< what the reader dropped or assumed, for the scene author
};

} // namespace flexgraph
