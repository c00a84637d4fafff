#pragma once
/// Reads SOFA's .trian triangulations: the point count, one "x y z" line a
/// point, the triangle count, and one "a b c n0 n1 n2" line a triangle, n_i
/// being the triangle across the edge opposite vertex i (-1 on the border).
/// The border edges (b c for n0, c a for n1, a b for n2) and the triangles
/// having one are listed, as SOFA's MeshTrianLoader lists them. Counts must
/// match the lines, indices must be in range. Errors are std::runtime_error
/// "FILE:LINE: what".

#include <string>

#include "components/loader/LoadedMesh.h"

namespace flexgraph {

struct LoadedTrian {
    LoadedMesh mesh;
    std::vector<Edge> borderEdges;
    std::vector<Index> borderTriangles;
};

LoadedTrian readTrian(const std::string& file);

} // namespace flexgraph
