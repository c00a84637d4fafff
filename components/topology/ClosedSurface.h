#pragma once
/// The closed surface a SparseGridTopology voxelises: triangles over points
/// (m), quads split in two (0 1 2, 0 2 3), checked to enclose a volume. A
/// surface is closed when it has no border and a consistent orientation:
/// every edge is used as often from a to b as from b to a. An edge-manifold
/// surface (each edge in exactly 2 triangles, opposite ways) is the usual
/// case; the weaker rule also admits meshes where several sheets meet along
/// an edge (SOFA's dragon.obj has edges in 4, 6 and 8 triangles), on which
/// the winding number (WindingNumber.h) is still an integer off the surface.

#include <string>
#include <vector>

#include "framework/math/Types.h"

namespace flexgraph {

struct ClosedSurface {
    std::vector<Vec3> points;
    std::vector<Triangle> triangles;
};

/// Builds the surface; throws ComponentError naming the first (lowest
/// numbered) unmatched edge, an index out of range, or an empty surface.
/// `source` names where the surface came from, for the messages.
ClosedSurface makeClosedSurface(std::vector<Vec3> points, const std::vector<Triangle>& triangles,
                                const std::vector<Quad>& quads, const std::string& source);

} // namespace flexgraph
