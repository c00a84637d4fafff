/// TriangleFEMForceField<Vec3d> (SOFA's tag and fields): the membrane of
/// MembraneForceField.h with a thickness (the energy is sum_e A_e h W(F_e),
/// E in Pa), plane stress or plane strain, on a topology's triangles, or, when
/// it has none, on its quads split as SOFA splits them, (q0 q1 q2) and
/// (q0 q2 q3). `initialPoints`, when set, are the rest positions (SOFA's
/// meaning); otherwise the state's rest positions are.
///
/// The same element as TriangularFEMForceField: in SOFA both compute the
/// same force for `large` (a QR frame on the current edge x1 - x0 and the
/// current shape's strain-displacement matrix); what differs is the
/// fields: a scalar youngModulus and poissonRatio, thickness, planeStrain,
/// initialPoints and the quads.

#include "components/shell/MembraneForceField.h"
#include "framework/core/Node.h"
#include "framework/core/ObjectFactory.h"
#include "framework/mechanics/MechanicalState.h"
#include "framework/mechanics/StateComponent.h"
#include "framework/topology/Topology.h"

namespace flexgraph {

namespace {

class TriangleFEMForceField final : public shell::MembraneForceField {
public:
    Data<std::string> d_method{
        this, "method", "large",
        "large: corotated, with the polar rotation (an exact energy; SOFA's QR rotation agrees to first order "
        "in the strain); small: linear elasticity, invariant under translations only",
        rules::oneOf({"large", "small"})};
    Data<double> d_young{this, "youngModulus", 1000.0, "Young's modulus (Pa); SOFA's default 1000"};
    Data<double> d_poisson{this, "poissonRatio", 0.3,
                           "Poisson's ratio: in (-1, 0.5] for plane stress, (-1, 0.5) for plane strain; SOFA's "
                           "default 0.3"};
    Data<double> d_thickness{this, "thickness", 1.0, "thickness of the sheet (m); SOFA's default 1",
                             rules::positive<double>()};
    Data<bool> d_planeStrain{this, "planeStrain", false,
                             "plane strain (a slice of a long body, eps_33 = 0) instead of plane stress (a thin "
                             "sheet, sigma_33 = 0)"};
    Data<std::vector<Vec3>> d_initialPoints{
        this, "initialPoints", {}, "rest positions (m); default: the state's rest positions"};
    Link<MechanicalState> l_state{this, "mstate", "the state; default: the one in this node or an ancestor",
                                  "MechanicalState"};
    Link<Topology> l_topology{
        this, "topology", "the triangles (or quads); default: the topology in this node or an ancestor", "Topology"};

    void init(InitContext& ctx) override {
        const MechanicalState& state = resolveState<Vec3Types>(ctx, *this, l_state);
        const Topology& topology = resolveDependency(ctx, *this, l_topology, "topology");
        std::vector<Triangle> triangles = topology.triangles();
        if (triangles.empty())
            for (const Quad& q : topology.quads()) {
                triangles.push_back({q[0], q[1], q[2]});
                triangles.push_back({q[0], q[2], q[3]});
            }
        if (triangles.empty())
            throw ComponentError(topology.path() + " has neither triangles nor quads");
        std::vector<Vec3> rest = state.restCenters();
        if (d_initialPoints.isSet()) {
            if (d_initialPoints.value().size() != rest.size())
                throw ComponentError("initialPoints has " + std::to_string(d_initialPoints.value().size()) +
                                     " points but " + state.path() + " has " + std::to_string(rest.size()));
            rest = d_initialPoints.value();
        }
        build(state, triangles, rest, {d_young.value()}, {d_poisson.value()}, d_thickness.value(),
              d_planeStrain.value(),
              d_method.value() == "small" ? shell::MembraneMethod::Small : shell::MembraneMethod::Large);
    }
};

const bool registered = registerComponent<TriangleFEMForceField>(
    {.tag = "TriangleFEMForceField",
     .description = "Membrane of linear triangles (or split quads) with a thickness, plane stress or strain "
                    "(SOFA's tag): corotated with the polar rotation (large) or linear (small); exact energy, "
                    "force and stiffness",
     .templateName = "Vec3d",
     .templateAliases = {"Vec3f"}});

} // namespace
} // namespace flexgraph
