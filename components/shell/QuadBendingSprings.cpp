/// QuadBendingSprings<Vec3d> (SOFA's tag and fields): SOFA's
/// SpringForceField-based bending springs of a quad mesh. For each edge (a, b)
/// the first quad on it is paired with each later one, and each pair gives two
/// linear springs, one through each end: from a's other neighbour in the first
/// quad to a's other neighbour in the later one, and likewise for b (on a grid:
/// springs two cells long across the edge). Each pair of points gets one spring
/// (SOFA keeps a set of the pairs made). Rest lengths are the distances at the
/// positions at init (SOFA reads `position`). Physics: BendingSprings.h.
///
/// How it differs from QuadularBendingSprings, which builds the same pairs on
/// edges with exactly two quads: SOFA's defaults (stiffness 100 N/m, damping
/// 5 N s/m); no duplicates (on a grid QuadularBendingSprings makes the spring
/// through an inner vertex twice, once per edge along it: 24 springs on a 3 x 3
/// grid, here 16); an edge with three or more quads gets springs to the first.

#include "components/shell/BendingSprings.h"
#include "framework/core/ObjectFactory.h"
#include "framework/mechanics/MechanicalState.h"
#include "framework/topology/Topology.h"

namespace flexgraph {

namespace {

class QuadBendingSprings final : public shell::BendingSpringsForceField {
public:
    QuadBendingSprings()
        : BendingSpringsForceField(100.0, 5.0, "quads") {}

private:
    std::vector<SpringNetwork::Spring> buildSprings(const Topology& topology,
                                                    const MechanicalState& state) const override {
        if (topology.quads().empty())
            throw ComponentError(topology.path() + " has no quads");
        const std::vector<Vec3> initial = state.centers();
        return shell::bendingSprings(
            shell::quadsAroundEdges(topology.quads(), initial.size(), state.path()), initial, d_stiffness.value(),
            d_damping.value(), {.onlyEdgesWithTwo = false, .throughBothEnds = true, .distinctPairs = true}, "quads");
    }
};

const bool registered = registerComponent<QuadBendingSprings>(
    {.tag = "QuadBendingSprings",
     .description = "SOFA's spring bending of quads: two springs across every edge, through its ends, between the "
                    "first quad on it and each later one, each pair of points once",
     .templateName = "Vec3d",
     .templateAliases = {"Vec3f"}});

} // namespace
} // namespace flexgraph
