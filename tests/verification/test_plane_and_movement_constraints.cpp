// FixedPlaneProjectiveConstraint and LinearMovementProjectiveConstraint
// (SOFA's projective constraints), against closed forms:
//  - FixedPlane selects indices plus the points strictly between dmin and
//    dmax, fixes them along an axis direction and lets them slide across it;
//    along a tilted direction a point slides down the plane with the
//    projected acceleration g - n (n . g) exactly (explicit Euler);
//  - LinearMovement puts its points at x0 + m(t) (or m(t)) with the motion's
//    velocity, in implicit and explicit dynamics, Rigid3d frames included,
//    and releases them after the last key time, as SOFA.

#include <cmath>
#include <numbers>
#include <string>

#include <gtest/gtest.h>

#include "components/state/MechanicalObject.h"
#include "framework/core/Error.h"

#include "support/TestScene.h"

namespace flexgraph {
namespace {

TEST(FixedPlaneConstraint, SelectsTheSlabAndFixesOnlyAlongTheDirection) {
    auto sim = test::makeSimulation(R"(<Node name="root" gravity="3 0 -9.81" dt="0.01">
  <EulerImplicitSolver/> <SparseLDLSolver/>
  <MechanicalObject name="dofs" position="0 0 0  1 0 0.05  0 1 0.1  0 0 1  2 0 -0.099"/>
  <UniformMass vertexMass="0.1"/>
  <FixedPlaneProjectiveConstraint direction="0 0 1" dmin="-0.1" dmax="0.1" indices="3"/>
</Node>)");
    const DofMap& map = test::firstSystem(*sim).dofMap();
    // Points 0, 1, 4 lie strictly inside the slab, 2 is on its bound (out), 3 is listed.
    for (int point : {0, 1, 3, 4}) {
        EXPECT_EQ(map.role(3 * point + 2), DofMap::Role::Fixed) << point;
        EXPECT_TRUE(map.isFree(3 * point) && map.isFree(3 * point + 1)) << point;
    }
    EXPECT_TRUE(map.isFree(3 * 2 + 2));
    for (int n = 0; n < 10; ++n)
        sim->step();
    const auto& x = test::componentAt<MechanicalObject3>(*sim, "/dofs").d_position.value();
    EXPECT_EQ(x[1].z(), 0.05);  // held along z
    EXPECT_GT(x[1].x(), 1.001); // pushed along x by the gravity's x part
    EXPECT_LT(x[2].z(), 0.05);  // free: falls
}

TEST(FixedPlaneConstraint, TiltedDirectionSlidesDownThePlaneAtTheProjectedAcceleration) {
    auto sim = test::makeSimulation(R"(<Node name="root" gravity="0 -9.81 0" dt="0.01">
  <EulerExplicitSolver/>
  <MechanicalObject name="dofs" position="0.2 0.3 0.1"/>
  <UniformMass vertexMass="0.3"/>
  <FixedPlaneProjectiveConstraint direction="1 1 0" indices="0"/>
</Node>)");
    const Vec3 n = Vec3(1, 1, 0).normalized(), g(0, -9.81, 0), x0(0.2, 0.3, 0.1);
    const Vec3 a = g - n * n.dot(g);
    const auto& dofs = test::componentAt<MechanicalObject3>(*sim, "/dofs");
    const double h = 0.01;
    for (int k = 1; k <= 50; ++k) {
        sim->step();
        const Vec3 x = dofs.d_position.value()[0];
        EXPECT_NEAR(n.dot(x - x0), 0, 1e-14) << k;
        EXPECT_LT((x - (x0 + h * h * a * 0.5 * k * (k + 1))).norm(), 1e-12) << k;
        EXPECT_LT((dofs.d_velocity.value()[0] - k * h * a).norm(), 1e-12) << k;
    }
}

std::string movingPoint(const std::string& solver, const std::string& extra = "") {
    return R"(<Node name="root" gravity="0 0 -9.81" dt="0.1">
  )" + solver +
           R"(
  <MechanicalObject name="dofs" position="1 1 1  0 0 0"/>
  <UniformMass vertexMass="0.2"/>
  <LinearMovementProjectiveConstraint indices="0" keyTimes="0 1 2" movements="0 0 0  1 0 0  1 2 0" )" +
           extra + R"(/>
  <SpringForceField spring="0 1 50 0 1.7"/>
</Node>)";
}

/// x0 + m(t) for the movement above.
Vec3 prescribed(double t) {
    return Vec3(1, 1, 1) + (t <= 1 ? Vec3(t, 0, 0) : Vec3(1, 2 * (t - 1), 0));
}

TEST(LinearMovementConstraint, PointsFollowTheMovementWithItsVelocity) {
    for (const std::string solver : {"<EulerImplicitSolver/> <SparseLDLSolver/>", "<EulerExplicitSolver/>"}) {
        auto sim = test::makeSimulation(movingPoint(solver));
        const auto& dofs = test::componentAt<MechanicalObject3>(*sim, "/dofs");
        for (int k = 1; k <= 20; ++k) {
            sim->step();
            const double t = 0.1 * k;
            EXPECT_LT((dofs.d_position.value()[0] - prescribed(t)).norm(), 1e-12) << solver << " t " << t;
            const Vec3 velocity = t <= 1 + 1e-9 ? Vec3(1, 0, 0) : Vec3(0, 2, 0);
            EXPECT_LT((dofs.d_velocity.value()[0] - velocity).norm(), 1e-9) << solver << " t " << t;
        }
        // The spring pulls the free point along.
        EXPECT_GT(dofs.d_position.value()[1].norm(), 0.1) << solver;
        // After the last key time the point is free (SOFA): gravity acts on it.
        const double zEnd = dofs.d_position.value()[0].z();
        sim->step();
        sim->step();
        EXPECT_LT(dofs.d_position.value()[0].z(), zEnd - 0.01) << solver;
    }
}

TEST(LinearMovementConstraint, AbsoluteMovementsArePositions) {
    auto sim =
        test::makeSimulation(movingPoint("<EulerImplicitSolver/> <SparseLDLSolver/>", "relativeMovements=\"0\""));
    const auto& dofs = test::componentAt<MechanicalObject3>(*sim, "/dofs");
    for (int k = 1; k <= 15; ++k)
        sim->step();
    EXPECT_LT((dofs.d_position.value()[0] - Vec3(1, 1, 0)).norm(), 1e-12);
}

TEST(LinearMovementConstraint, RigidFrameTurnsByTheInterpolatedEulerAngles) {
    auto sim = test::makeSimulation(R"(<Node name="root" gravity="0 0 -9.81" dt="0.05">
  <EulerImplicitSolver/> <SparseLDLSolver/>
  <MechanicalObject template="Rigid3d" name="frame" position="0 1 0 0 0 0.3826834 0.9238795"/>
  <UniformMass vertexMass="1 1 [0.1 0 0,0 0.1 0,0 0 0.1]"/>
  <LinearMovementProjectiveConstraint template="Rigid3d" keyTimes="0 1" movements="0 0 0 0 0 0  0 0 -1 0 0 1.5"/>
</Node>)");
    const auto& frame = test::componentAt<MechanicalObjectRigid3>(*sim, "/frame");
    const Quat r0(0.9238795, 0, 0, 0.3826834);
    for (int k = 1; k <= 10; ++k)
        sim->step();
    const Rigid3 pose = frame.d_position.value()[0];
    EXPECT_LT((pose.center - Vec3(0, 1, -0.5)).norm(), 1e-12);
    const Quat expected = (r0.normalized() * Quat(Eigen::AngleAxisd(0.75, Vec3::UnitZ()))).normalized();
    EXPECT_NEAR(pose.orientation.angularDistance(expected), 0, 1e-12);
    EXPECT_LT((frame.d_velocity.value()[0] - (Vec6() << 0, 0, -1, 0, 0, 1.5).finished()).norm(), 1e-9);
}

// SOFA's Euler angles (createQuaterFromEuler, order ZYX): angles (0.3, -0.7,
// 1.1) are the quaternion below, computed from SOFA's formula (x y z w).
TEST(LinearMovementConstraint, EulerAnglesAreSofas) {
    auto sim = test::makeSimulation(R"(<Node name="root" gravity="0 0 0" dt="0.5">
  <EulerImplicitSolver/> <SparseLDLSolver/>
  <MechanicalObject template="Rigid3d" name="frame" position="0 0 0 0 0 0 1"/>
  <UniformMass vertexMass="1 1 [0.1 0 0,0 0.1 0,0 0 0.1]"/>
  <LinearMovementProjectiveConstraint template="Rigid3d" keyTimes="0 1" movements="0 0 0 0 0 0  0 0 0 0.3 -0.7 1.1"/>
</Node>)");
    sim->step();
    sim->step();
    const Quat q = test::componentAt<MechanicalObjectRigid3>(*sim, "/frame").d_position.value()[0].orientation;
    const Quat sofa(0.76506218, 0.29689154, -0.21567241, 0.52916981); // Eigen's order: w x y z
    EXPECT_NEAR(q.angularDistance(sofa), 0, 1e-7);
}

TEST(LinearMovementConstraint, AFixedPointCannotAlsoMove) {
    try {
        test::makeSimulation(R"(<Node name="root" dt="0.1">
  <EulerImplicitSolver/> <SparseLDLSolver/>
  <MechanicalObject position="0 0 0  1 0 0"/>
  <UniformMass vertexMass="1"/>
  <FixedProjectiveConstraint indices="0"/>
  <LinearMovementProjectiveConstraint indices="0" keyTimes="0 1" movements="0 0 0  1 0 0"/>
</Node>)");
        FAIL() << "accepted";
    } catch (const SceneError& e) {
        EXPECT_NE(std::string(e.what()).find("test.xml:6"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("cannot also follow a prescribed movement"), std::string::npos)
            << e.what();
    }
}

} // namespace
} // namespace flexgraph
