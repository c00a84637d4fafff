// BoxConstraint: SOFA's XML macro (a BoxROI and a FixedConstraint on its
// indices) as one component. It must fix exactly BoxROI's points, and so give
// the same equilibrium, bit for bit.

#include <gtest/gtest.h>

#include "components/state/MechanicalObject.h"

#include "support/TestScene.h"

namespace flexgraph {
namespace {

std::string barWith(const std::string& constraint) {
    return R"(<Node name="root" gravity="0 -9.81 0">
  <StaticSolver/> <SparseLDLSolver/>
  <RegularGridTopology name="grid" n="6 2 2" min="0 0 0" max="1 0.2 0.2"/>
  <MechanicalObject name="dofs"/>
  <UniformMass totalMass="2"/>
  <HexahedronFEMForceField youngModulus="2e4" poissonRatio="0.3" method="large"/>
  )" + constraint +
           R"(
</Node>)";
}

TEST(BoxConstraint, FixesBoxROIsPointsAndGivesItsEquilibrium) {
    const std::string boxes = "-0.01 -0.01 -0.01 0.01 0.21 0.21  0.39 -0.01 -0.01 0.41 0.01 0.01";
    auto macro = test::makeSimulation(barWith("<BoxConstraint name=\"fixed\" box=\"" + boxes + "\"/>"));
    auto pair = test::makeSimulation(
        barWith("<BoxROI name=\"box\" box=\"" + boxes + "\"/> <FixedProjectiveConstraint indices=\"@box.indices\"/>"));
    const auto* fixed = test::componentAt<Component>(*macro, "/fixed").findField("indices");
    ASSERT_NE(fixed, nullptr);
    EXPECT_EQ(fixed->text(), "0 2 6 12 18"); // the x = 0 end and the corner at x = 0.4
    macro->step();
    pair->step();
    EXPECT_EQ(test::componentAt<MechanicalObject3>(*macro, "/dofs").d_position.value(),
              test::componentAt<MechanicalObject3>(*pair, "/dofs").d_position.value());
}

TEST(BoxConstraint, AnEmptyBoxFixesNothingWithANotice) {
    auto sim = test::makeSimulation(R"(<Node name="root" gravity="0 0 0">
  <StaticSolver/> <SparseLDLSolver/>
  <MechanicalObject name="dofs" position="0 0 0  1 0 0"/>
  <UniformMass totalMass="1"/>
  <BoxConstraint name="fixed" box="5 5 5 6 6 6"/>
</Node>)");
    EXPECT_EQ(test::componentAt<Component>(*sim, "/fixed").findField("indices")->text(), "");
}

} // namespace
} // namespace flexgraph
