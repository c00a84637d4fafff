// scenes/examples/soft_organ.xml, the multi-model scene: a tetrahedral
// body held only by springs on mapped points. Once it has settled, the
// springs' forces, which reach the body through its BarycentricMapping, carry
// its whole weight: sum_i k (x_rest,i - x_i) = -m g, with m from the mass
// matrix (J^T M J is not involved: the mass is on the independent nodes).

#include <gtest/gtest.h>

#include "framework/io/SceneLoader.h"

#include "support/TestScene.h"

namespace flexgraph {
namespace {

TEST(SoftOrganScene, MappedLigamentsCarryTheWeightAtRest) {
    Diagnostics notices;
    Simulation sim(loadScene(std::string(FLEXGRAPH_SOURCE_DIR) + "/scenes/examples/soft_organ.xml", notices));
    sim.init();
    for (int i = 0; i < 300; ++i) // 3 s: the damped sway has died out
        sim.step();
    MechanicalSystem& system = test::firstSystem(sim);
    Configuration q;
    DofVector v;
    system.gather(q, v);
    DofVector up = DofVector::Zero(system.dofCount());
    for (int d = 2; d < system.dofCount(); d += 3)
        up[d] = 1.0;
    const double mass = 2 * system.kineticEnergy(q, up);
    EXPECT_NEAR(mass, 1060 * 0.26 * 0.13 * 0.085, 1e-9 * mass); // the grid's box, density 1060 kg/m^3
    const auto& anchors = test::componentAt<MechanicalState>(sim, "/root/organ/ligaments/anchors");
    const std::vector<Vec3> rest = anchors.restCenters(), now = anchors.centers();
    Vec3 carried = Vec3::Zero();
    for (std::size_t i = 0; i < rest.size(); ++i)
        carried += 500.0 * (rest[i] - now[i]);
    EXPECT_NEAR(carried.z(), mass * 9.81, 2e-3 * mass * 9.81) << "springs carry " << carried.transpose();
    EXPECT_LT(std::abs(carried.x()) + std::abs(carried.y()), 1e-3 * mass * 9.81);
    EXPECT_LT(v.norm(), 1e-3) << "not settled";
}

} // namespace
} // namespace flexgraph
