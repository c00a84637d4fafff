#include "components/visual/OglModelFaces.h"

#include "framework/core/Error.h"
#include "framework/mechanics/IndexCheck.h"
#include "framework/topology/BoundarySurface.h"

namespace flexgraph {

OglModelFaces OglModelFaces::fromFields(const std::vector<Triangle>& triangles, const std::vector<Quad>& quads,
                                        std::string origin) {
    return {triangles, quads, std::move(origin)};
}

OglModelFaces OglModelFaces::fromTopology(const Topology& topology) {
    const std::string origin = "the topology '" + topology.path() + "'";
    if (!topology.tetrahedra().empty())
        return {extractBoundarySurface(topology.tetrahedra()).triangles, {}, origin};
    if (!topology.triangles().empty()) // a grid lists both: its triangles split its quads
        return {topology.triangles(), {}, origin};
    return {{}, topology.quads(), origin};
}

std::vector<Triangle> OglModelFaces::stateSurface(const Topology& topology) {
    if (!topology.tetrahedra().empty())
        return extractBoundarySurface(topology.tetrahedra()).triangles;
    if (!topology.triangles().empty()) // a grid lists both: its triangles split its quads
        return topology.triangles();
    std::vector<Triangle> split; // a surface of quads (SOFA's QuadSetTopologyContainer), as SOFA splits them
    split.reserve(2 * topology.quads().size());
    for (const Quad& q : topology.quads()) {
        split.push_back({q[0], q[1], q[2]});
        split.push_back({q[0], q[2], q[3]});
    }
    return split;
}

std::vector<Triangle> OglModelFaces::drawnTriangles(std::size_t vertexCount, const std::string& owner,
                                                    bool mayBeEmpty) const {
    if (triangles.empty() && quads.empty() && !mayBeEmpty)
        throw ComponentError("no triangles or quads to draw in " + origin);
    std::vector<Triangle> out;
    out.reserve(triangles.size() + 2 * quads.size());
    for (std::size_t k = 0; k < triangles.size(); ++k) {
        for (Index i : triangles[k])
            requireIndexBelow(i, vertexCount, owner, "triangle " + std::to_string(k) + "'s vertex", "vertices");
        out.push_back(triangles[k]);
    }
    for (std::size_t k = 0; k < quads.size(); ++k) {
        const Quad& q = quads[k];
        for (Index i : q)
            requireIndexBelow(i, vertexCount, owner, "quad " + std::to_string(k) + "'s vertex", "vertices");
        out.push_back({q[0], q[1], q[2]});
        out.push_back({q[0], q[2], q[3]});
    }
    return out;
}

} // namespace flexgraph
