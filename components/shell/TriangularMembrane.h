#pragma once
/// The fields and set-up that SOFA's TriangularFEMForceField and
/// TriangularFEMForceFieldOptim share: the membrane of MembraneForceField.h on
/// the topology's triangles, with no thickness (youngModulus per unit
/// thickness, N/m: the energy is sum_e A_e W(F_e) with A_e the rest area), and
/// youngModulus and poissonRatio of one value or one per triangle, as in SOFA.

#include <vector>

#include "components/shell/MembraneForceField.h"
#include "framework/core/Data.h"
#include "framework/core/Link.h"
#include "framework/mechanics/MechanicalState.h"
#include "framework/topology/Topology.h"

namespace flexgraph {
namespace shell {

class TriangularMembrane : public MembraneForceField {
public:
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

protected:
    /// Resolves the state and the topology and builds the membrane on its
    /// triangles, whose rest shape is the state's scaled by `restScale`.
    /// Throws ComponentError when the topology has no triangles.
    void buildOnTriangles(InitContext& ctx, double restScale, MembraneMethod method);
};

} // namespace shell
} // namespace flexgraph
