/// QuadularBendingSprings<Vec3d> (SOFA's tag and fields): for each edge (a, b)
/// shared by exactly two quads, two linear springs, one through each end: from
/// a's other neighbour in the first quad to a's other neighbour in the second,
/// and likewise for b (on a grid: springs two cells long, across the edge).
/// This is SOFA's construction, duplicates included: on a grid the spring
/// through a vertex is made once for each of the two edges along it that have
/// quads on both sides, as SOFA makes it (QuadBendingSprings makes it once).
/// Rest lengths come from the rest shape. Physics: BendingSprings.h.

#include "components/shell/BendingSprings.h"
#include "framework/core/ObjectFactory.h"
#include "framework/mechanics/MechanicalState.h"
#include "framework/topology/Topology.h"

namespace flexgraph {

namespace {

class QuadularBendingSprings final : public shell::BendingSpringsForceField {
public:
    QuadularBendingSprings()
        : BendingSpringsForceField(1e5, 1.0, "quads") {}

private:
    std::vector<SpringNetwork::Spring> buildSprings(const Topology& topology,
                                                    const MechanicalState& state) const override {
        if (topology.quads().empty())
            throw ComponentError(topology.path() + " has no quads");
        const std::vector<Vec3> rest = state.restCenters();
        return shell::bendingSprings(shell::quadsAroundEdges(topology.quads(), rest.size(), state.path()), rest,
                                     d_stiffness.value(), d_damping.value(),
                                     {.onlyEdgesWithTwo = true, .throughBothEnds = true}, "quads");
    }
};

const bool registered = registerComponent<QuadularBendingSprings>(
    {.tag = "QuadularBendingSprings",
     .description = "Two springs across every edge shared by two quads, through its ends (SOFA's bending springs of "
                    "quad meshes)",
     .templateName = "Vec3d",
     .templateAliases = {"Vec3f"}});

} // namespace
} // namespace flexgraph
