/// TriangularFEMForceField<Vec3d> (SOFA's tag and fields): a membrane of linear
/// triangles, corotated (`large`) or linear (`small`): MembraneForceField.h.
/// SOFA's component has no thickness: its youngModulus is per unit thickness,
/// so the energy is sum_e A_e W(F_e) with A_e the rest area (m^2) and E in N/m
/// (a sheet of thickness h and modulus E' has E = E' h). youngModulus and
/// poissonRatio take one value, or one per triangle, as in SOFA. SOFA's show*
/// display fields are accepted with a notice (framework/core/DisplayOnly.h).

#include "components/shell/MembraneForceField.h"
#include "framework/core/Node.h"
#include "framework/core/ObjectFactory.h"
#include "framework/mechanics/MechanicalState.h"
#include "framework/mechanics/StateComponent.h"
#include "framework/topology/Topology.h"

namespace flexgraph {

namespace {

class TriangularFEMForceField final : public shell::MembraneForceField {
public:
    Data<std::string> d_method{
        this, "method", "large",
        "large: corotated, with the polar rotation (an exact energy; SOFA's QR rotation agrees to first order "
        "in the strain); small: linear plane-stress elasticity, invariant under translations only",
        rules::oneOf({"large", "small"})};
    Data<std::vector<double>> d_young{this,
                                      "youngModulus",
                                      {1000.0},
                                      "Young's modulus per unit thickness (N/m: E h of a sheet of thickness h), one "
                                      "value or one per triangle; SOFA's default 1000"};
    Data<std::vector<double>> d_poisson{this,
                                        "poissonRatio",
                                        {0.3},
                                        "Poisson's ratio, plane stress, in (-1, 0.5]; one value or one per "
                                        "triangle; SOFA's default 0.3"};
    Link<MechanicalState> l_state{this, "mstate", "the state; default: the one in this node or an ancestor",
                                  "MechanicalState"};
    Link<Topology> l_topology{this, "topology", "the triangles; default: the topology in this node or an ancestor",
                              "Topology"};

    void init(InitContext& ctx) override {
        const MechanicalState& state = resolveState<Vec3Types>(ctx, *this, l_state);
        const Topology& topology = resolveDependency(ctx, *this, l_topology, "topology");
        if (topology.triangles().empty())
            throw ComponentError(topology.path() + " has no triangles");
        build(state, topology.triangles(), state.restCenters(), d_young.value(), d_poisson.value(), 1.0, false,
              d_method.value() == "small" ? shell::MembraneMethod::Small : shell::MembraneMethod::Large);
    }
};

const bool registered = registerComponent<TriangularFEMForceField>(
    {.tag = "TriangularFEMForceField",
     .description = "Membrane of linear triangles, plane stress (SOFA's tag): corotated with the polar rotation "
                    "(large) or linear (small); exact energy, force and stiffness",
     .templateName = "Vec3d",
     .templateAliases = {"Vec3f"}});

} // namespace
} // namespace flexgraph
