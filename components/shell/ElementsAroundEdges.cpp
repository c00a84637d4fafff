#include "components/shell/ElementsAroundEdges.h"

#include <algorithm>

namespace flexgraph::shell {

namespace {

std::pair<Index, Index> sorted(Index a, Index b) {
    return {std::min(a, b), std::max(a, b)};
}

} // namespace

SidesOfEdges trianglesAroundEdges(const std::vector<Triangle>& triangles, std::size_t pointCount,
                                  const std::string& statePath) {
    requireCornersIn(triangles, "triangle", pointCount, statePath);
    SidesOfEdges around;
    for (std::size_t t = 0; t < triangles.size(); ++t) {
        const Triangle& tri = triangles[t];
        for (int k = 0; k < 3; ++k)
            around[sorted(tri[(k + 1) % 3], tri[(k + 2) % 3])].push_back({t, tri[k], tri[k]});
    }
    return around;
}

SidesOfEdges quadsAroundEdges(const std::vector<Quad>& quads, std::size_t pointCount, const std::string& statePath) {
    requireCornersIn(quads, "quad", pointCount, statePath);
    SidesOfEdges around;
    for (std::size_t q = 0; q < quads.size(); ++q) {
        const Quad& quad = quads[q];
        for (int k = 0; k < 4; ++k) {
            // The edge (quad[k], quad[k + 1]); quad[k - 1] is joined to quad[k], quad[k + 2] to quad[k + 1].
            const Index a = quad[k], b = quad[(k + 1) % 4];
            const Index nearA = quad[(k + 3) % 4], nearB = quad[(k + 2) % 4];
            around[sorted(a, b)].push_back(a < b ? EdgeSide{q, nearA, nearB} : EdgeSide{q, nearB, nearA});
        }
    }
    return around;
}

} // namespace flexgraph::shell
