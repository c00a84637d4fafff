/// TriangleBendingSprings<Vec3d> (SOFA's tag and fields): SOFA's
/// StiffSpringForceField-based bending springs of a triangle mesh. Each edge
/// walked by the topology's triangles, then by its quads split as SOFA splits
/// them, (q0 q1 q2) and (q0 q2 q3), gets a linear spring from the corner
/// opposite it in the first element on it to the opposite corner of each later
/// one. Rest lengths are the distances at the positions at init (SOFA reads
/// `position`, not `rest_position`). Physics: BendingSprings.h.
///
/// How it differs from TriangularBendingSprings, which builds the same spring
/// on an edge with exactly two triangles: SOFA's defaults (stiffness 100 N/m,
/// damping 5 N s/m, those of SpringForceField); the quads; an edge with three or
/// more elements gets springs to the first (TriangularBendingSprings: none);
/// and a grid listing each quad both as two triangles and as a quad (SOFA's
/// RegularGridTopology does) gets every spring twice, as in SOFA, whose extra
/// springs from a corner to itself (no length, no force) are left out here.

#include "components/shell/BendingSprings.h"
#include "framework/core/ObjectFactory.h"
#include "framework/mechanics/MechanicalState.h"
#include "framework/topology/Topology.h"

namespace flexgraph {

namespace {

class TriangleBendingSprings final : public shell::BendingSpringsForceField {
public:
    TriangleBendingSprings()
        : BendingSpringsForceField(100.0, 5.0, "triangles") {}

private:
    std::vector<SpringNetwork::Spring> buildSprings(const Topology& topology,
                                                    const MechanicalState& state) const override {
        const std::vector<Vec3> initial = state.centers();
        shell::requireCornersIn(topology.quads(), "quad", initial.size(), state.path());
        std::vector<Triangle> triangles = topology.triangles();
        for (const Quad& q : topology.quads()) {
            triangles.push_back({q[0], q[1], q[2]});
            triangles.push_back({q[0], q[2], q[3]});
        }
        if (triangles.empty())
            throw ComponentError(topology.path() + " has neither triangles nor quads");
        return shell::bendingSprings(
            shell::trianglesAroundEdges(triangles, initial.size(), state.path()), initial, d_stiffness.value(),
            d_damping.value(), {.onlyEdgesWithTwo = false, .skipSamePoint = true},
            topology.quads().empty() ? "triangles" : "triangles (the quads' halves numbered after them)");
    }
};

const bool registered = registerComponent<TriangleBendingSprings>(
    {.tag = "TriangleBendingSprings",
     .description = "SOFA's stiff-spring bending of triangles (and split quads): a spring across every edge between "
                    "the opposite corners of the first element on it and of each later one",
     .templateName = "Vec3d",
     .templateAliases = {"Vec3f"}});

} // namespace
} // namespace flexgraph
