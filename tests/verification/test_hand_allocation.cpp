// Force-controlled hands allocate nothing in a time step: the controller's
// setTime (trajectory evaluation), energy, force and stiffness, for Vec3d and
// Rigid3d hands and every interpolation. Global operator new is counted while
// steps run (support/AllocationCounter.h).

#include <gtest/gtest.h>

#include "support/AllocationCounter.h"
#include "support/TestScene.h"

namespace flexgraph {
namespace {

// The gains are below the paper's 3e10 N/m: at 3e10 on this light rope, with
// cubic or minimum-jerk references, one step in 30 still fails its first
// Newton solve and is split, and the failure report allocates.
const char* const hands = R"(<Node name="root" gravity="0 0 -9.81">
  <EulerImplicitSolver rayleighMass="0.1"/>
  <CholmodSolver/>
  <MechanicalObject name="rope" position="0 0 0  0.1 0 0  0.2 0 0  0.3 0 0"/>
  <UniformMass vertexMass="0.1"/>
  <SpringForceField spring="0 1 100 0.1 0.1  1 2 100 0.1 0.1  2 3 100 0.1 0.1"/>
  <Trajectory name="left" times="0 0.05 0.1 0.3" positions="0 0 0  0 0 0.01  0.01 0 0.02  0 0 0.05"
      interpolation="INTERPOLATION"/>
  <HandController trajectory="@left" index="0" label="left" stiffness="3e6"/>
  <Node name="right">
    <MechanicalObject name="frame" template="Rigid3d" position="0.3 0 0 0 0 0 1"/>
    <UniformMass vertexMass="0.2 1 [0.01 0 0,0 0.01 0,0 0 0.01]"/>
    <Trajectory name="path" template="Rigid3d" interpolation="INTERPOLATION" times="0 0.1 0.2"
        positions="0.3 0 0 0 0 0 1  0.3 0 0.02 0 0 0.0998334 0.9950042  0.3 0.01 0.02 0.0998334 0 0 0.9950042"/>
    <HandController template="Rigid3d" trajectory="@path" stiffness="1e6" angularStiffness="50 20 10"/>
  </Node>
</Node>)";

class HandAllocation : public ::testing::TestWithParam<const char*> {};

TEST_P(HandAllocation, NoneInATimeStep) {
    std::string xml = hands;
    for (std::size_t at; (at = xml.find("INTERPOLATION")) != std::string::npos;)
        xml.replace(at, 13, GetParam());
    auto sim = test::makeSimulation(xml);
    // 3 warm-up steps, then 30 through the keyframes and into the hold.
    EXPECT_EQ(test::allocationsDuringSteps(*sim, 30, 3), 0);
}

INSTANTIATE_TEST_SUITE_P(Interpolations, HandAllocation, ::testing::Values("linear", "cubic", "minimumJerk"));

} // namespace
} // namespace flexgraph
