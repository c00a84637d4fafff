// MuJoCo's discipline for TetrahedronFEMForceField: once warmed up, a time
// step of a clamped bar allocates no memory, for each method and with the
// von Mises output on (it is refreshed in place after each step).

#include <gtest/gtest.h>

#include "support/AllocationCounter.h"
#include "support/TestScene.h"

namespace flexgraph {
namespace {

class LinearTetrahedronNoAllocation : public ::testing::TestWithParam<const char*> {};

TEST_P(LinearTetrahedronNoAllocation, InATimeStep) {
    auto sim = test::makeSimulation(std::string(R"(<Node name="root" gravity="0 -9.81 0" dt="0.01">
  <DefaultAnimationLoop/>
  <EulerImplicitSolver rayleighMass="0.1"/>
  <CholmodSolver/>
  <RegularGridTopology name="grid" min="0 0 0" max="0.1 0.02 0.02" n="6 3 3"/>
  <MechanicalObject name="dofs"/>
  <TetrahedronSetTopologyContainer name="tetrahedra"/>
  <Hexa2TetraTopologicalMapping input="@grid" output="@tetrahedra"/>
  <DiagonalMass massDensity="1000"/>
  <TetrahedronFEMForceField youngModulus="1e5" poissonRatio="0.4" computeVonMisesStress="2" method=")") +
                                    GetParam() + R"("/>
  <BoxROI name="clamp" box="-0.001 -1 -1 0.001 1 1"/>
  <FixedProjectiveConstraint indices="@clamp.indices"/>
</Node>)");
    EXPECT_EQ(test::allocationsDuringSteps(*sim, 20), 0);
}

INSTANTIATE_TEST_SUITE_P(Methods, LinearTetrahedronNoAllocation, ::testing::Values("small", "polar", "svd", "large"));

} // namespace
} // namespace flexgraph
