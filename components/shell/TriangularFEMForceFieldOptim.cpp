/// TriangularFEMForceFieldOptim<Vec3d> (SOFA's tag and fields): SOFA's faster
/// version of TriangularFEMForceField, the same corotational triangle of Nesme,
/// Payan and Faure (2005); here the same element, MembraneForceField.h (`large`:
/// the corotated energy with the polar rotation; E per unit thickness, N/m).
/// restScale scales the rest triangles (SOFA's pre-stretched material: 0.97
/// makes the sheet 3 % smaller at rest, so it starts stretched). SOFA's
/// component has no method field, yet its scenes set method="large"; it is
/// accepted, and only "large", its one method. Its damping (a ratio of damping
/// to stiffness) is refused unless 0, its default: no damping of that kind is
/// implemented here.

#include "components/shell/MembraneForceField.h"
#include "framework/core/Node.h"
#include "framework/core/ObjectFactory.h"
#include "framework/mechanics/MechanicalState.h"
#include "framework/mechanics/StateComponent.h"
#include "framework/topology/Topology.h"

namespace flexgraph {

namespace {

class TriangularFEMForceFieldOptim final : public shell::MembraneForceField {
public:
    Data<std::vector<double>> d_young{this,
                                      "youngModulus",
                                      {1000.0},
                                      "Young's modulus per unit thickness (N/m), one value or one per triangle; "
                                      "SOFA's default 1000"};
    Data<std::vector<double>> d_poisson{this,
                                        "poissonRatio",
                                        {0.3},
                                        "Poisson's ratio, plane stress, in (-1, 0.5]; one value or one per "
                                        "triangle; SOFA's default 0.3"};
    Data<double> d_restScale{this, "restScale", 1.0,
                             "scale of the rest triangles (a pre-stretched sheet when below 1); SOFA's default 1",
                             rules::positive<double>()};
    Data<double> d_damping{this, "damping", 0.0,
                           "SOFA's ratio of damping to stiffness: only 0 (its default) is supported",
                           Rule<double>{"0", [](const double& v) {
                                            return v == 0 ? std::string()
                                                          : std::string("only 0 is supported: SOFA's damping ratio "
                                                                        "is not implemented (use the ODE solver's "
                                                                        "Rayleigh damping)");
                                        }}};
    Data<std::string> d_method{this, "method", "large",
                               "not a field of SOFA's component, which SOFA's scenes set anyway: only large, "
                               "the corotated element, its one method",
                               rules::oneOf({"large"})};
    Link<MechanicalState> l_state{this, "mstate", "the state; default: the one in this node or an ancestor",
                                  "MechanicalState"};
    Link<Topology> l_topology{this, "topology", "the triangles; default: the topology in this node or an ancestor",
                              "Topology"};

    void init(InitContext& ctx) override {
        const MechanicalState& state = resolveState<Vec3Types>(ctx, *this, l_state);
        const Topology& topology = resolveDependency(ctx, *this, l_topology, "topology");
        if (topology.triangles().empty())
            throw ComponentError(topology.path() + " has no triangles");
        std::vector<Vec3> rest = state.restCenters();
        for (Vec3& x : rest) // every rest edge scaled alike: the origin does not matter
            x *= d_restScale.value();
        build(state, topology.triangles(), rest, d_young.value(), d_poisson.value(), 1.0, false,
              shell::MembraneMethod::Large);
    }
};

const bool registered = registerComponent<TriangularFEMForceFieldOptim>(
    {.tag = "TriangularFEMForceFieldOptim",
     .description = "SOFA's optimised corotational triangle: the membrane of TriangularFEMForceField (large), with "
                    "SOFA's restScale",
     .templateName = "Vec3d",
     .templateAliases = {"Vec3f"}});

} // namespace
} // namespace flexgraph
