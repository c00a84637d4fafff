// SOFA's planar rigid frames (MechanicalObject template="Rigid2d": x y theta)
// and the components templated on them: how their fields are read and
// placed, their mass and loads against closed forms, and RigidMapping from a
// frame to Vec2d points (a body turned by a load on a point it carries).

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "components/state/MechanicalObject.h"

#include "support/TestScene.h"

namespace flexgraph {
namespace {

constexpr double pi = std::numbers::pi;

TEST(MechanicalObjectRigid2, ReadsXYThetaAndTurnsAboutZ) {
    auto sim = test::makeSimulation(R"(<Node name="root">
  <MechanicalObject template="Rigid2" name="frames" position="1 0 0.25  0 2 -1" velocity="0 0 3"
                    rotation="0 0 90" translation="0 0 5"/>
</Node>)");
    const auto& frames = test::componentAt<MechanicalObjectRigid2>(*sim, "/root/frames");
    EXPECT_EQ(frames.templateName(), "Rigid2d");
    EXPECT_EQ(frames.kind(), StateKind::Rigid2);
    ASSERT_EQ(frames.size(), 2);
    EXPECT_EQ(frames.coordCount(), 6);
    EXPECT_EQ(frames.dofCount(), 6);
    // The origin (1, 0) turned 90 degrees about z is (0, 1); the frame turns by the same angle.
    const Rigid2& f = frames.d_position.value()[0];
    EXPECT_LT((f.center - Vec2(0, 1)).norm(), 1e-15);
    EXPECT_NEAR(f.angle, 0.25 + pi / 2, 1e-15);
    EXPECT_LT((frames.centers()[1] - Vec3(-2, 0, 0)).norm(), 1e-15) << "the z translation leaves the plane";
    EXPECT_EQ(frames.d_velocity.value()[1], Vec3(0, 0, 3)) << "one velocity is used for every frame";
}

TEST(MechanicalObjectRigid2, FollowsALoadersPointsUnturned) {
    auto sim = test::makeSimulation(R"(<Node name="root">
  <MeshTopology name="mesh" position="1 2 3  4 5 6" edges="0 1"/>
  <Node name="frames"><MechanicalObject template="Rigid2d" name="dofs" src="@../mesh"/></Node>
</Node>)");
    const auto& frames = test::componentAt<MechanicalObjectRigid2>(*sim, "/root/frames/dofs");
    ASSERT_EQ(frames.size(), 2);
    EXPECT_EQ(frames.d_position.value()[1], (Rigid2{Vec2(4, 5), 0.0}));
}

TEST(MechanicalObjectRigid2, AContextTemplateChoosesThePlanarVariants) {
    auto sim = test::makeSimulation(R"(<Node name="root">
  <MechanicalObject template="Rigid2d" name="dofs" position="0 0 0  1 0 0"/>
  <UniformMass name="mass" totalMass="2"/>
  <FixedProjectiveConstraint name="fixed" indices="0"/>
  <PartialFixedProjectiveConstraint name="partial" indices="1" fixedDirections="0 1 0"/>
  <ConstantForceField name="load" indices="1" force="1 0 0.5"/>
</Node>)");
    for (const char* name : {"mass", "fixed", "partial", "load"})
        EXPECT_EQ(test::componentAt<Component>(*sim, std::string("/root/") + name).templateName(), "Rigid2d") << name;
}

// Implicit Euler under constant loads is exact in the velocity, v_n = n h a:
// the weight acts on the origin (gravity's x and y), a constant force adds to
// it, and a constant torque turns the frame at tau / (m I), I the inertia per
// unit mass of SOFA's Rigid2dMass "mass volume inertia".
TEST(UniformMassRigid2, ConstantLoadsAccelerateTheOriginAndTheAngle) {
    auto sim = test::makeSimulation(R"(<Node name="root" gravity="2 -9.81 7" dt="0.01">
  <EulerImplicitSolver rayleighStiffness="0" rayleighMass="0"/> <SparseLDLSolver/>
  <MechanicalObject template="Rigid2d" name="frames" position="0 0 0  1 0 0"/>
  <UniformMass vertexMass="0.5 1 0.08"/>
  <ConstantForceField indices="1" force="0.25 0 0.3"/>
  <PartialFixedProjectiveConstraint indices="0" fixedDirections="1 1 0"/>
</Node>)");
    for (int n = 0; n < 10; ++n)
        sim->step();
    const auto& frames = test::componentAt<MechanicalObjectRigid2>(*sim, "/root/frames");
    const std::vector<Vec3>& v = frames.d_velocity.value();
    EXPECT_EQ(v[0].head<2>(), Vec2::Zero()) << "the origin of frame 0 is held";
    EXPECT_NEAR(v[0].z(), 0.0, 1e-15) << "frame 0 takes no torque";
    EXPECT_NEAR(v[1].x(), 10 * 0.01 * (2.0 + 0.25 / 0.5), 1e-9);
    EXPECT_NEAR(v[1].y(), 10 * 0.01 * -9.81, 1e-9);
    EXPECT_NEAR(v[1].z(), 10 * 0.01 * 0.3 / (0.5 * 0.08), 1e-9);
}

// totalMass shares the mass and gives each frame SOFA's unit inertia per
// unit mass: the kinetic energy of (vx, vy, w) is m/2 (vx^2 + vy^2 + w^2).
TEST(UniformMassRigid2, TotalMassGivesUnitInertiaPerUnitMass) {
    auto sim = test::makeSimulation(R"(<Node name="root" gravity="0 0 0" dt="0.1">
  <EulerImplicitSolver rayleighStiffness="0" rayleighMass="0"/> <SparseLDLSolver/>
  <MechanicalObject template="Rigid2d" name="frames" position="0 0 0  1 0 0" velocity="1 -2 3"/>
  <UniformMass name="mass" totalMass="4"/>
</Node>)");
    MechanicalSystem& system = test::firstSystem(*sim);
    Configuration q;
    DofVector v;
    system.gather(q, v);
    EXPECT_NEAR(system.kineticEnergy(q, v), 2 * 0.5 * 2.0 * (1 + 4 + 9), 1e-12);
}

// SOFA's example of a planar RigidMapping: a frame held in translation turns
// under a load (1, -1) on the point (1, 0) it carries. The statics has the
// arm along the load, theta = -pi/4, the point at (1, -1) / sqrt(2).
TEST(RigidMappingRigid2, ABodyTurnsUntilItsArmLiesAlongTheLoad) {
    auto sim = test::makeSimulation(R"(<Node name="root" gravity="0 0 0">
  <Node name="body">
    <StaticSolver/> <SparseLDLSolver/>
    <MechanicalObject template="Rigid2" name="frame"/>
    <PartialFixedProjectiveConstraint fixedDirections="1 1 0"/>
    <UniformMass template="Rigid2" totalMass="1"/>
    <Node name="tip">
      <MechanicalObject template="Vec2" name="point" position="1 0"/>
      <RigidMapping template="" input="@.." output="@." index="0"/>
      <ConstantForceField forces="1 -1" indices="0"/>
    </Node>
  </Node>
</Node>)");
    sim->step();
    const auto& frame = test::componentAt<MechanicalObjectRigid2>(*sim, "/root/body/frame");
    const auto& point = test::componentAt<MechanicalObject2>(*sim, "/root/body/tip/point");
    // Newton stops where the energy's change reaches round-off: E - E_min =
    // (sqrt 2 / 2) d^2 is 1e-16 J at d = 1.3e-8 rad (measured).
    EXPECT_NEAR(frame.d_position.value()[0].angle, -pi / 4, 1e-7);
    EXPECT_EQ(frame.d_position.value()[0].center, Vec2::Zero());
    EXPECT_LT((point.d_position.value()[0] - Vec2(1, -1) / std::sqrt(2.0)).norm(), 1e-7);
}

// A compound pendulum: a frame pinned at its origin carries a point mass m at
// distance L (a mass on the mapped state, J^T M J) and has its own inertia
// m_f I. For small swings its period is T = 2 pi sqrt((m_f I + m L^2) / (m g L)).
// Implicit Euler with a small step keeps the period to O(h^2 omega^2).
TEST(RigidMappingRigid2, CompoundPendulumSwingsWithTheClosedFormPeriod) {
    auto sim = test::makeSimulation(R"(<Node name="root" gravity="0 -9.81 0" dt="0.0005">
  <EulerImplicitSolver rayleighStiffness="0" rayleighMass="0"/> <SparseLDLSolver/>
  <MechanicalObject template="Rigid2" name="frame" position="0 0 0.05"/>
  <PartialFixedProjectiveConstraint fixedDirections="1 1 0"/>
  <UniformMass vertexMass="0.3 1 0.02"/>
  <Node name="bob">
    <MechanicalObject template="Vec2" name="point" position="0 -0.8"/>
    <RigidMapping globalToLocalCoords="0"/>
    <UniformMass vertexMass="0.2"/>
  </Node>
</Node>)");
    const double inertia = 0.3 * 0.02 + 0.2 * 0.8 * 0.8;
    const double period = 2 * pi * std::sqrt(inertia / (0.2 * 9.81 * 0.8));
    const auto& frame = test::componentAt<MechanicalObjectRigid2>(*sim, "/root/frame");
    // The times the angle crosses zero going down, linearly interpolated.
    std::vector<double> crossings;
    double previous = frame.d_position.value()[0].angle;
    for (int n = 1; n <= 12000 && crossings.size() < 3; ++n) {
        sim->step();
        const double angle = frame.d_position.value()[0].angle;
        if (previous > 0 && angle <= 0)
            crossings.push_back(0.0005 * (n - 1 + previous / (previous - angle)));
        previous = angle;
    }
    ASSERT_EQ(crossings.size(), 3u);
    const double measured = (crossings[2] - crossings[0]) / 2;
    EXPECT_NEAR(measured / period, 1.0, 1e-3) << "measured " << measured << " s, closed form " << period << " s";
}

} // namespace
} // namespace flexgraph
