/// TriangularBendingSprings<Vec3d> (SOFA's tag and fields): for each edge shared
/// by exactly two triangles, a linear spring between the two vertices opposite
/// it, with the rest length their distance in the rest shape (SOFA's
/// definition; boundary edges, with one triangle, and non-manifold ones, with
/// more than two, get none, as in SOFA). Physics: BendingSprings.h.
///
/// A spring across a flat fold has no linear bending stiffness: folding the
/// two triangles by an angle theta shortens it by O(theta^2), so its energy
/// grows like theta^4 (docs/verification.md, "Membranes and bending springs").

#include "components/shell/BendingSprings.h"
#include "framework/core/ObjectFactory.h"
#include "framework/mechanics/MechanicalState.h"
#include "framework/topology/Topology.h"

namespace flexgraph {

namespace {

class TriangularBendingSprings final : public shell::BendingSpringsForceField {
public:
    TriangularBendingSprings()
        : BendingSpringsForceField(1e5, 1.0, "triangles") {}

private:
    std::vector<SpringNetwork::Spring> buildSprings(const Topology& topology,
                                                    const MechanicalState& state) const override {
        if (topology.triangles().empty())
            throw ComponentError(topology.path() + " has no triangles");
        const std::vector<Vec3> rest = state.restCenters();
        return shell::bendingSprings(shell::trianglesAroundEdges(topology.triangles(), rest.size(), state.path()), rest,
                                     d_stiffness.value(), d_damping.value(), {.onlyEdgesWithTwo = true}, "triangles");
    }
};

const bool registered = registerComponent<TriangularBendingSprings>(
    {.tag = "TriangularBendingSprings",
     .description = "A spring across every edge shared by two triangles, between their opposite corners (SOFA's "
                    "bending springs)",
     .templateName = "Vec3d",
     .templateAliases = {"Vec3f"}});

} // namespace
} // namespace flexgraph
