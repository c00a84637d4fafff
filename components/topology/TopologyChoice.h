#pragma once
/// Which topology a component uses when its node holds several. SOFA's most
/// common deformable node holds a RegularGridTopology and the
/// TetrahedronSetTopologyContainer that a Hexa2TetraTopologicalMapping fills
/// from it (same points, hexahedra in one, tetrahedra in the other); SOFA
/// takes one by declaration order. flexgraph chooses by content, so the
/// order of tags does not matter, and an ambiguous choice is still an error:
///   points      a state takes its node's topologies' points when they all
///               hold the same points (those that hold any);
///   volume      a force field, mass or ROI takes, in the nearest node holding
///               topologies, the only one there or else the only one with tetrahedra.
/// Each candidate is initialised first (ctx.require), so a mapping's output
/// is full when it is looked at.

#include <string>
#include <vector>

#include "framework/core/Component.h"
#include "framework/core/Error.h"
#include "framework/core/Node.h"
#include "framework/topology/Topology.h"

namespace flexgraph {

/// The topologies of the nearest node (from `start` up) that holds any, initialised.
inline std::vector<Topology*> topologiesOfNearestNode(InitContext& ctx, const Node& start, bool ownNodeOnly) {
    for (const Node* n = &start; n != nullptr; n = ownNodeOnly ? nullptr : n->parent()) {
        std::vector<Topology*> found;
        for (const auto& c : n->components())
            if (auto* t = dynamic_cast<Topology*>(c.get())) {
                ctx.require(*c);
                found.push_back(t);
            }
        if (!found.empty())
            return found;
    }
    return {};
}

inline std::string componentNames(const std::vector<Topology*>& topologies) {
    std::string names;
    for (Topology* t : topologies)
        names += (names.empty() ? "" : ", ") + t->name();
    return names;
}

/// The topology whose points a state in `node` takes: nullptr if the node has
/// none; throws ComponentError when its topologies hold different points.
inline Topology* pointTopologyOfNode(InitContext& ctx, const Node& node) {
    const std::vector<Topology*> all = topologiesOfNearestNode(ctx, node, true);
    Topology* chosen = nullptr;
    for (Topology* t : all) {
        if (t->points().empty())
            continue;
        if (chosen != nullptr && t->points() != chosen->points())
            throw ComponentError("node " + node.path() + " has topologies with different points (" +
                                 componentNames(all) + "); choose one with a link");
        if (chosen == nullptr)
            chosen = t;
    }
    return chosen != nullptr ? chosen : (all.empty() ? nullptr : all.front());
}

/// The topology of the nearest node (from `start` up) holding topologies: the
/// only one there, or, when there are several, the only one with tetrahedra.
/// nullptr when no node holds a topology; throws ComponentError when the
/// choice is ambiguous.
inline Topology* volumeTopologyInContext(InitContext& ctx, const Node& start) {
    const std::vector<Topology*> all = topologiesOfNearestNode(ctx, start, false);
    if (all.size() <= 1)
        return all.empty() ? nullptr : all.front();
    std::vector<Topology*> withTetrahedra;
    for (Topology* t : all)
        if (!t->tetrahedra().empty())
            withTetrahedra.push_back(t);
    if (withTetrahedra.size() != 1)
        throw ComponentError("node " + all.front()->node()->path() + " has " + std::to_string(all.size()) +
                             " topologies (" + componentNames(all) + "), " + std::to_string(withTetrahedra.size()) +
                             " of them with tetrahedra; choose one with a link");
    return withTetrahedra.front();
}

/// A component's topology: its link if the scene wrote one, else volumeTopologyInContext.
/// Throws ComponentError when there is none.
inline Topology& linkedOrVolumeTopology(InitContext& ctx, const Component& self, const Link<Topology>& link) {
    if (link.get() != nullptr)
        return resolveDependency(ctx, self, link, "topology");
    Topology* t = volumeTopologyInContext(ctx, *self.node());
    if (t == nullptr)
        throw ComponentError("no topology found in node " + self.node()->path() +
                             " or its ancestors; add one or set '" + link.name() + "'");
    return *t;
}

} // namespace flexgraph
