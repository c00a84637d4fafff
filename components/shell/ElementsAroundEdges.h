#pragma once
/// The triangles or quads around each edge of a surface mesh, as the bending
/// components (SOFA's bending springs and FastTriangularBendingSprings) walk
/// them: for every edge, each element on it, in the order the elements are
/// listed, with its corners off the edge next to each end of the edge.

#include <array>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "framework/core/Error.h"
#include "framework/topology/Topology.h"

namespace flexgraph::shell {

/// One element on an edge (first, second), first < second: its corner off the
/// edge joined to `first` and the one joined to `second`. A triangle has one
/// corner off the edge, the one opposite it: both are that corner.
struct EdgeSide {
    std::size_t element; ///< its index in the list walked
    Index nearFirst;
    Index nearSecond;
};

/// Every edge (its ends sorted), in increasing order, with the elements on it.
using SidesOfEdges = std::map<std::pair<Index, Index>, std::vector<EdgeSide>>;

/// Throws ComponentError naming the first element (`kind` i) with a corner
/// past `pointCount`, the points of the state named `statePath`.
template <std::size_t N>
void requireCornersIn(const std::vector<std::array<Index, N>>& elements, const char* kind, std::size_t pointCount,
                      const std::string& statePath) {
    for (std::size_t i = 0; i < elements.size(); ++i)
        for (const Index corner : elements[i])
            if (corner >= pointCount)
                throw ComponentError(std::string(kind) + " " + std::to_string(i) + " uses point " +
                                     std::to_string(corner) + ", but " + statePath + " has " +
                                     std::to_string(pointCount));
}

/// The triangles around each edge. Throws ComponentError when a triangle uses a
/// point past `pointCount` (the points of the state named `statePath`).
SidesOfEdges trianglesAroundEdges(const std::vector<Triangle>& triangles, std::size_t pointCount,
                                  const std::string& statePath);

/// The quads around each edge; likewise.
SidesOfEdges quadsAroundEdges(const std::vector<Quad>& quads, std::size_t pointCount, const std::string& statePath);

} // namespace flexgraph::shell
