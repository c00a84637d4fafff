// SOFA's 1-D and 2-D point states (MechanicalObject template="Vec1d" /
// "Vec2d"): how their fields are read and placed, their 3-D centres, and the
// components templated on them (UniformMass, ConstantForceField,
// RestShapeSpringsForceField, FixedProjectiveConstraint) in a run.

#include <cmath>

#include <gtest/gtest.h>

#include "components/state/MechanicalObject.h"

#include "support/TestScene.h"

namespace flexgraph {
namespace {

TEST(MechanicalObjectVec1, ReadsOneNumberPerPointAndCentresOnTheXAxis) {
    auto sim = test::makeSimulation(R"(<Node name="root">
  <MechanicalObject template="Vec1" name="dofs" position="0 1.5 -2" velocity="0.5" translation="1 7 9"/>
</Node>)");
    const auto& dofs = test::componentAt<MechanicalObject1>(*sim, "/root/dofs");
    EXPECT_EQ(dofs.templateName(), "Vec1d");
    EXPECT_EQ(dofs.kind(), StateKind::Vec1);
    ASSERT_EQ(dofs.size(), 3);
    EXPECT_EQ(dofs.coordCount(), 3);
    EXPECT_EQ(dofs.dofCount(), 3);
    // The translation moves a 1-D point along x only (its y and z are cut off).
    EXPECT_EQ(dofs.d_position.value()[2][0], -1.0);
    EXPECT_EQ(dofs.d_velocity.value().size(), 3u) << "one velocity is used for every point";
    EXPECT_EQ(dofs.centers()[1], Vec3(2.5, 0, 0));
}

TEST(MechanicalObjectVec2, PlacementActsInThePlane) {
    auto sim = test::makeSimulation(R"(<Node name="root">
  <MechanicalObject template="Vec2d" name="dofs" position="1 0  0 2" rotation="0 0 90" translation="0 0 5"/>
</Node>)");
    const auto& dofs = test::componentAt<MechanicalObject2>(*sim, "/root/dofs");
    EXPECT_EQ(dofs.templateName(), "Vec2d");
    ASSERT_EQ(dofs.size(), 2);
    EXPECT_EQ(dofs.dofCount(), 4);
    // (1, 0) turned 90 degrees about z is (0, 1); the z translation leaves the plane.
    EXPECT_LT((dofs.centers()[0] - Vec3(0, 1, 0)).norm(), 1e-15);
    EXPECT_LT((dofs.centers()[1] - Vec3(-2, 0, 0)).norm(), 1e-15);
}

TEST(MechanicalObjectVec2, TakesTheFirstCoordinatesOfItsTopologysPoints) {
    auto sim = test::makeSimulation(R"(<Node name="root">
  <MeshTopology position="1 2 3  4 5 6" edges="0 1"/>
  <MechanicalObject template="Vec2" name="dofs"/>
</Node>)");
    const auto& dofs = test::componentAt<MechanicalObject2>(*sim, "/root/dofs");
    ASSERT_EQ(dofs.size(), 2);
    EXPECT_EQ(dofs.centers()[1], Vec3(4, 5, 0));
}

TEST(MechanicalObjectVec1, AContextTemplateChoosesTheVec1Variants) {
    auto sim = test::makeSimulation(R"(<Node name="root" gravity="2 -9.81 0">
  <MechanicalObject template="Vec1" name="dofs" position="0 1"/>
  <UniformMass name="mass" vertexMass="1"/>
  <FixedProjectiveConstraint name="fixed" indices="0"/>
</Node>)");
    EXPECT_EQ(test::componentAt<Component>(*sim, "/root/mass").templateName(), "Vec1d");
    EXPECT_EQ(test::componentAt<Component>(*sim, "/root/fixed").templateName(), "Vec1d");
}

// Implicit Euler under a constant force is exact in the velocity: v_n = n h a.
// Gravity acts on a 1-D point through its x component (SOFA's convention), a
// ConstantForceField adds its one component, and the fixed point stays put.
TEST(UniformMassVec1, FallsAlongXUnderGravityAndALoad) {
    auto sim = test::makeSimulation(R"(<Node name="root" gravity="2 -9.81 0" dt="0.01">
  <EulerImplicitSolver rayleighStiffness="0" rayleighMass="0"/> <SparseLDLSolver/>
  <MechanicalObject template="Vec1" name="dofs" position="0 1"/>
  <UniformMass vertexMass="0.5"/>
  <ConstantForceField template="Vec1" indices="1" force="0.25"/>
  <FixedProjectiveConstraint template="Vec1" indices="0"/>
</Node>)");
    for (int n = 0; n < 10; ++n)
        sim->step();
    const auto& dofs = test::componentAt<MechanicalObject1>(*sim, "/root/dofs");
    EXPECT_EQ(dofs.d_position.value()[0][0], 0.0);
    const double a = 2.0 + 0.25 / 0.5;
    EXPECT_NEAR(dofs.d_velocity.value()[1][0], 10 * 0.01 * a, 1e-9);
}

// A 2-D spring to rest and gravity in the plane: the static equilibrium is
// x0 + m g / k, in both components.
TEST(RestShapeSpringsVec2, StaticEquilibriumUnderGravity) {
    auto sim = test::makeSimulation(R"(<Node name="root" gravity="1 -9.81 4">
  <StaticSolver/> <SparseLDLSolver/>
  <MechanicalObject template="Vec2" name="dofs" position="0.5 2"/>
  <UniformMass vertexMass="0.2"/>
  <RestShapeSpringsForceField template="Vec2" stiffness="40"/>
</Node>)");
    sim->step();
    const auto& dofs = test::componentAt<MechanicalObject2>(*sim, "/root/dofs");
    EXPECT_NEAR(dofs.d_position.value()[0][0], 0.5 + 0.2 * 1 / 40, 1e-12);
    EXPECT_NEAR(dofs.d_position.value()[0][1], 2 - 0.2 * 9.81 / 40, 1e-12);
}

} // namespace
} // namespace flexgraph
