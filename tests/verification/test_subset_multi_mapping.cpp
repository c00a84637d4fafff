// SubsetMultiMapping (components/mapping/SubsetMultiMapping.cpp) against the
// same physics written without it: springs and masses on a state that joins
// points of two bodies move those bodies as interaction springs and their
// own masses do; and a mapping chained after the multi-mapping follows.

#include <gtest/gtest.h>

#include "support/TestScene.h"

namespace flexgraph {
namespace {

// Two bodies, each with a mass; two springs between them. {JOINED} is where
// the springs (and a third mass) sit.
std::string twoBodies(const std::string& joined) {
    return R"(
<Node name="root" dt="0.01" gravity="0 -9.81 0">
  <EulerImplicitSolver rayleighStiffness="0.05"/> <SparseLDLSolver/>
  <Node name="a">
    <MechanicalObject name="dofs" position="0 0 0  1 0 0  1 1 0" velocity="0 0 1  0 0 0  0.5 0 0"/>
    <UniformMass vertexMass="0.3"/>
    <RestShapeSpringsForceField points="0" stiffness="500"/>
  </Node>
  <Node name="b">
    <MechanicalObject name="dofs" position="3 0 0  3 1 0.5"/>
    <UniformMass vertexMass="0.2"/>
  </Node>
)" + joined +
           "</Node>\n";
}

void expectSameMotion(Simulation& a, Simulation& b) {
    for (const char* path : {"/root/a/dofs", "/root/b/dofs"}) {
        const auto pa = test::componentAt<MechanicalState>(a, path).centers();
        const auto pb = test::componentAt<MechanicalState>(b, path).centers();
        ASSERT_EQ(pa.size(), pb.size());
        for (std::size_t i = 0; i < pa.size(); ++i)
            EXPECT_LT((pa[i] - pb[i]).norm(), 1e-10) << path << " point " << i;
    }
}

TEST(SubsetMultiMapping, SpringsOnAJoinedStateMoveTheBodiesAsInteractionSpringsDo) {
    // Joined points: a2, b0, a0, b1. Springs 0-1 (a2-b0) and 2-3 (a0-b1).
    auto mapped = test::makeSimulation(twoBodies(R"(
  <Node name="joined">
    <MechanicalObject name="points"/>
    <SubsetMultiMapping input="@../a/dofs @../b/dofs" indexPairs="0 2  1 0  0 0  1 1"/>
    <SpringForceField spring="0 1 80 0.5 1.5  2 3 30 0 2"/>
  </Node>
)"));
    auto direct = test::makeSimulation(twoBodies(R"(
  <SpringForceField object1="@a/dofs" object2="@b/dofs" spring="2 0 80 0.5 1.5  0 1 30 0 2"/>
)"));
    for (int step = 0; step < 30; ++step) {
        mapped->step();
        direct->step();
    }
    expectSameMotion(*mapped, *direct);
    // The joined state was published at phi(q): its point 1 is b's point 0.
    const auto joined = test::componentAt<MechanicalState>(*mapped, "/root/joined/points").centers();
    const auto b = test::componentAt<MechanicalState>(*mapped, "/root/b/dofs").centers();
    EXPECT_EQ(joined[1], b[0]);
    EXPECT_GT((b[0] - Vec3(3, 0, 0)).norm(), 1e-3) << "the springs moved nothing";
}

TEST(SubsetMultiMapping, AMassOnTheJoinedStateAddsToThePointsItCopies) {
    // A mass on the joined state's points, through the mapping, against the
    // same extra mass on the bodies' own points (a second UniformMass would
    // be refused, so the direct scene carries it in its masses' values).
    auto mapped = test::makeSimulation(twoBodies(R"(
  <Node name="joined">
    <MechanicalObject name="points"/>
    <SubsetMultiMapping input="@../a/dofs @../b/dofs" indexPairs="0 1  1 1"/>
    <UniformMass vertexMass="0.5"/>
    <SpringForceField spring="0 1 40 0 1"/>
  </Node>
)"));
    MechanicalSystem& system = test::firstSystem(*mapped);
    Configuration q;
    DofVector v;
    system.gather(q, v);
    DenseAccumulator m(system.dofCount());
    system.addMassMatrix(q, m, 1.0);
    // a's three points, then b's two: a1 and b1 carry the joined mass too.
    const double expected[] = {0.3, 0.8, 0.3, 0.2, 0.7};
    for (int p = 0; p < 5; ++p)
        for (int c = 0; c < 3; ++c)
            EXPECT_DOUBLE_EQ(m.matrix(3 * p + c, 3 * p + c), expected[p]) << "point " << p;
    EXPECT_DOUBLE_EQ(m.matrix.sum(), 3 * (0.3 * 3 + 0.2 * 2 + 0.5 * 2));
}

TEST(SubsetMultiMapping, AChainAfterItFollowsBothBodies) {
    auto sim = test::makeSimulation(twoBodies(R"(
  <Node name="joined">
    <MechanicalObject name="points"/>
    <SubsetMultiMapping input="@../a/dofs @../b/dofs" indexPairs="0 2  1 0"/>
    <Node name="copy">
      <MechanicalObject name="points"/>
      <IdentityMapping/>
      <SpringForceField spring="0 1 80 0.5 1.5"/>
    </Node>
  </Node>
)"));
    auto direct = test::makeSimulation(twoBodies(R"(
  <SpringForceField object1="@a/dofs" object2="@b/dofs" spring="2 0 80 0.5 1.5"/>
)"));
    for (int step = 0; step < 20; ++step) {
        sim->step();
        direct->step();
    }
    expectSameMotion(*sim, *direct);
    EXPECT_EQ(test::firstSystem(*sim).dofCount(), 15) << "only the bodies' points are unknowns";
}

TEST(SubsetMultiMapping, RigidFramesGiveTheirCentres) {
    auto sim = test::makeSimulation(R"(
<Node name="root" dt="0.01">
  <EulerImplicitSolver/> <SparseLDLSolver/>
  <Node name="a"><MechanicalObject template="Rigid3d" name="frame" position="0 0 0 0 0 0 1" velocity="1 0 0 0 0 3"/>
    <UniformMass vertexMass="1"/></Node>
  <Node name="b"><MechanicalObject template="Rigid3d" name="frame" position="2 1 0 0 0 0 1"/>
    <UniformMass vertexMass="1"/></Node>
  <Node name="centres">
    <MechanicalObject name="points"/>
    <SubsetMultiMapping template="Rigid3,Vec3" input="@../b/frame @../a/frame" indexPairs="1 0  0 0"/>
  </Node>
</Node>)");
    const auto& centres = test::componentAt<MechanicalState>(*sim, "/root/centres/points");
    ASSERT_EQ(centres.size(), 2);
    EXPECT_EQ(centres.centers()[1], Vec3(2, 1, 0));
    sim->step();
    // Free flight: a's centre moved by v h, whatever its spin.
    EXPECT_NEAR(centres.centers()[0].x(), 0.01, 1e-12);
    EXPECT_EQ(centres.centers()[0], test::componentAt<MechanicalState>(*sim, "/root/a/frame").centers()[0]);
}

} // namespace
} // namespace flexgraph
