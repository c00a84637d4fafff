#pragma once
/// What SOFA's four spring-based bending components share: linear springs
/// (SpringNetwork.h: E = 1/2 k (d - L)^2 with its exact Hessian, damping along
/// the spring, implicit where SOFA's is explicit) across the edges where two
/// elements of a surface meet, built from the elements around each edge
/// (ElementsAroundEdges.h) by one of SOFA's two rules (BendingSpringRule), and
/// the fields stiffness, damping, mstate and topology.

#include <string>
#include <vector>

#include "components/shell/ElementsAroundEdges.h"
#include "components/spring/SpringNetwork.h"
#include "framework/core/Data.h"
#include "framework/core/Link.h"
#include "framework/mechanics/MechanicalState.h"
#include "framework/topology/Topology.h"

namespace flexgraph {
namespace shell {

/// How the elements on one edge are paired, and the springs of a pair.
struct BendingSpringRule {
    /// true: an edge with exactly two elements pairs them, any other edge gets
    /// none (SOFA's TriangularBendingSprings, QuadularBendingSprings); false:
    /// the first element on an edge is paired with each later one (SOFA's
    /// TriangleBendingSprings, QuadBendingSprings, whose edge map keeps the first).
    bool onlyEdgesWithTwo = true;
    /// true (quads): a spring through each end of the edge, between the two
    /// elements' corners joined to it; false (triangles): one spring between the
    /// corners opposite the edge.
    bool throughBothEnds = false;
    /// true: a pair of points gets one spring however many edges give it
    /// (SOFA's QuadBendingSprings keeps a set of the pairs made).
    bool distinctPairs = false;
    /// true: a pair naming one point twice (SOFA's TriangleBendingSprings on a
    /// grid that lists each quad both as two triangles and as a quad) is left
    /// out, its spring having d = L = 0 always, no energy and no force; false:
    /// it is an error (a zero rest length), as for any two coincident corners.
    bool skipSamePoint = false;
};

/// The springs of `rule` on the edges, with rest lengths the distances in
/// `rest`, all of the given stiffness and damping. `elements` ("triangles",
/// "quads") names them in errors. Throws ComponentError on a spring of zero
/// rest length (but see skipSamePoint).
std::vector<SpringNetwork::Spring> bendingSprings(const SidesOfEdges& sides, const std::vector<Vec3>& rest,
                                                  double stiffness, double damping, const BendingSpringRule& rule,
                                                  const std::string& elements);

/// A bending-spring component: its fields, the state and topology resolved,
/// and the springs of buildSprings() compiled into the system.
class BendingSpringsForceField : public SpringNetworkForceField {
    std::string elements_; // first: the fields' help below is made from it

public:
    Data<double> d_stiffness;
    Data<double> d_damping;
    Link<MechanicalState> l_state;
    Link<Topology> l_topology;

    void init(InitContext& ctx) override;
    void compileInto(SystemBuilder& builder) override;
    std::vector<const MechanicalState*> states() const override;
    /// The springs built at init (for tests and tools).
    const std::vector<SpringNetwork::Spring>& springs() const { return springs_; }

protected:
    /// SOFA's defaults for stiffness (N/m) and damping (N s/m); `elements`
    /// names what the springs are built on ("triangles", "quads"). init()
    /// throws ComponentError when buildSprings() finds no spring.
    BendingSpringsForceField(double defaultStiffness, double defaultDamping, const std::string& elements);
    virtual std::vector<SpringNetwork::Spring> buildSprings(const Topology& topology,
                                                            const MechanicalState& state) const = 0;

private:
    const MechanicalState* state_ = nullptr;
    std::vector<SpringNetwork::Spring> springs_;
};

} // namespace shell
} // namespace flexgraph
