#include "components/topology/ClosedSurface.h"

#include <map>

#include "framework/core/Error.h"
#include "framework/core/ValueTraits.h"

namespace flexgraph {

namespace {

void requireIndicesBelow(const std::vector<Triangle>& triangles, std::size_t count, const std::string& source) {
    for (std::size_t k = 0; k < triangles.size(); ++k)
        for (Index i : triangles[k])
            if (i >= count)
                throw ComponentError(source + ": facet " + std::to_string(k) + " uses point " + std::to_string(i) +
                                     " but there are " + std::to_string(count) + " points");
}

/// Throws for the lowest edge {a, b} not used as often a -> b as b -> a.
void requireMatchedEdges(const ClosedSurface& s, const std::string& source) {
    std::map<Edge, long> balance; // {a < b}: uses a -> b minus uses b -> a
    std::map<Edge, long> uses;
    for (const Triangle& t : s.triangles)
        for (int j = 0; j < 3; ++j) {
            const Index a = t[j], b = t[(j + 1) % 3];
            if (a == b)
                continue;
            const Edge key{std::min(a, b), std::max(a, b)};
            balance[key] += a < b ? 1 : -1;
            ++uses[key];
        }
    for (const auto& [edge, net] : balance) {
        if (net == 0)
            continue;
        const long total = uses.at(edge);
        const long forward = (total + net) / 2, backward = total - forward;
        const char* why = total % 2 != 0 ? "a border: the surface is open"
                          : total == 2   ? "two triangles meet there with the same orientation: one is turned "
                                           "inside out"
                                         : "the triangles meeting there are not consistently oriented";
        throw ComponentError(source + " is not a closed surface: the edge between points " + std::to_string(edge[0]) +
                             " (" + printValue(s.points[edge[0]]) + ") and " + std::to_string(edge[1]) + " (" +
                             printValue(s.points[edge[1]]) + ") is used " + std::to_string(forward) +
                             " time(s) from the first to the second and " + std::to_string(backward) +
                             " the other way (" + why +
                             "); SparseGridTopology needs a closed, consistently oriented surface");
    }
}

} // namespace

ClosedSurface makeClosedSurface(std::vector<Vec3> points, const std::vector<Triangle>& triangles,
                                const std::vector<Quad>& quads, const std::string& source) {
    ClosedSurface s{std::move(points), triangles};
    for (const Quad& q : quads) {
        s.triangles.push_back({q[0], q[1], q[2]});
        s.triangles.push_back({q[0], q[2], q[3]});
    }
    if (s.triangles.empty())
        throw ComponentError(source + " has " + std::to_string(s.points.size()) +
                             " points but no triangles or quads: SparseGridTopology voxelises a closed surface, not "
                             "a point cloud");
    requireIndicesBelow(s.triangles, s.points.size(), source);
    requireMatchedEdges(s, source);
    return s;
}

} // namespace flexgraph
