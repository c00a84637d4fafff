// CGLinearSolver on a semi-definite step matrix: a DOF with no mass and
// nothing acting on it has a zero row, which CG solves by leaving it where
// it is (SOFA's scenes put masses on mapped states only, leaving such DOFs);
// a force on such a DOF has no solution, and the step fails.

#include <gtest/gtest.h>

#include "support/TestScene.h"

namespace flexgraph {
namespace {

std::string scene(const std::string& forcedNode) {
    return R"(<Node name="root" dt="0.02" gravity="0 0 0">
  <EulerImplicitSolver/>
  <CGLinearSolver iterations="25" tolerance="1e-10" threshold="1e-20"/>
  <Node name="a"><MechanicalObject name="dofs" position="0 0 0"/><UniformMass vertexMass="2"/></Node>
  <Node name="b"><MechanicalObject name="dofs" position="1 0 0"/></Node>
  <Node name="push"><ConstantForceField mstate="@/root/)" +
           forcedNode + R"(/dofs" indices="0" forces="1 0 0"/></Node>
</Node>
)";
}

TEST(CgSemidefinite, AMasslessFreePointStaysWhileTheOthersMove) {
    auto sim = test::makeSimulation(scene("a"));
    sim->step();
    const auto a = test::componentAt<MechanicalState>(*sim, "/root/a/dofs").centers();
    const auto b = test::componentAt<MechanicalState>(*sim, "/root/b/dofs").centers();
    // Backward Euler from rest under a constant force: x = F h^2 / m.
    EXPECT_NEAR(a[0].x(), 1.0 * 0.02 * 0.02 / 2, 1e-12);
    EXPECT_EQ(b[0], Vec3(1, 0, 0));
}

TEST(CgSemidefinite, AForceOnAMasslessFreePointHasNoStep) {
    auto sim = test::makeSimulation(scene("b"));
    EXPECT_THROW(sim->step(), std::exception);
}

} // namespace
} // namespace flexgraph
