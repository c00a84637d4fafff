#include "components/shell/TriangularMembrane.h"

#include "framework/core/Node.h"
#include "framework/mechanics/MechanicalState.h"
#include "framework/mechanics/StateComponent.h"
#include "framework/topology/Topology.h"

namespace flexgraph::shell {

void TriangularMembrane::buildOnTriangles(InitContext& ctx, double restScale, MembraneMethod method) {
    const MechanicalState& state = resolveState<Vec3Types>(ctx, *this, l_state);
    const Topology& topology = resolveDependency(ctx, *this, l_topology, "topology");
    if (topology.triangles().empty())
        throw ComponentError(topology.path() + " has no triangles");
    std::vector<Vec3> rest = state.restCenters();
    for (Vec3& x : rest) // every rest edge scaled alike, the origin does not matter; x 1 is exact
        x *= restScale;
    build(state, topology.triangles(), rest, d_young.value(), d_poisson.value(), 1.0, false, method);
}

} // namespace flexgraph::shell
