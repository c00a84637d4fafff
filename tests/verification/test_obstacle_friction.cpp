// Friction of ObstacleContactForceField against Coulomb's law: a point mass
// sliding on a box (a table) under gravity decelerates at mu g; pushed
// tangentially below mu m g it sticks (creeps slower than
// frictionVelocityEps), above it accelerates at (F - mu m g) / m. And the
// lagged friction potential against finite differences, in the sticking
// and the sliding regime.

#include <cmath>
#include <sstream>

#include <gtest/gtest.h>

#include "components/contact/ObstacleContactForceField.h"
#include "components/state/MechanicalObject.h"
#include "framework/testing/ForceFieldChecker.h"

#include "support/TestScene.h"

namespace flexgraph {
namespace {

constexpr double m = 0.1, g = 9.81, k = 1e4, rc = 1.55e-3, mu = 0.3, dt = 1e-3;

/// A point mass resting (at penetration m g / k) on the top face z = 0 of a
/// table, with initial velocity vx and a push F along x.
std::string slidingScene(double vx, double push, const std::string& extra = "") {
    std::ostringstream s;
    s.precision(17);
    s << R"(<Node name="root" gravity="0 0 -9.81" dt=")" << dt << R"(">
  <EulerImplicitSolver/> <SparseLDLSolver/>
  <BoxObstacle name="table" center="0 0 -0.05" halfExtents="1 1 0.05"/>
  <MechanicalObject name="dofs" position="0 0 )"
      << rc - m * g / k << R"(" velocity=")" << vx << R"( 0 0"/>
  <UniformMass vertexMass=")"
      << m << R"("/>
  <ConstantForceField forces=")"
      << push << R"( 0 0"/>
  <ObstacleContactForceField name="contact" obstacles="@table" contactRadius=")"
      << rc << R"(" stiffness=")" << k << R"(" friction=")" << mu << R"(" )" << extra << R"(/>
</Node>)";
    return s.str();
}

/// x velocity after `steps` steps.
double velocityAfter(Simulation& sim, int steps) {
    for (int i = 0; i < steps; ++i)
        sim.step();
    return test::componentAt<MechanicalObject3>(sim, "/dofs").d_velocity.value()[0].x();
}

TEST(ObstacleFriction, SlidingDeceleratesAtMuG) {
    auto sim = test::makeSimulation(slidingScene(1.0, 0.0));
    const double v1 = velocityAfter(*sim, 50);  // t = 0.05 s
    const double v2 = velocityAfter(*sim, 200); // t = 0.25 s
    const double deceleration = (v1 - v2) / (200 * dt);
    std::printf("deceleration %.6g m/s^2, mu g = %.6g\n", deceleration, mu * g);
    EXPECT_NEAR(deceleration / (mu * g), 1.0, 0.02);
    // It stops (within the regularisation) once the velocity is gone: 1 / (mu g) = 0.34 s.
    const double v3 = velocityAfter(*sim, 300); // t = 0.55 s
    EXPECT_LT(std::abs(v3), 1e-3);
    EXPECT_EQ(test::componentAt<ObstacleContact>(*sim, "/contact").d_activeContacts.value(), 1u);
}

TEST(ObstacleFriction, SticksBelowThresholdAndSlidesAbove) {
    const double threshold = mu * m * g;
    {
        auto sim = test::makeSimulation(slidingScene(0.0, 0.5 * threshold));
        const double v = velocityAfter(*sim, 300);
        std::printf("push 0.5 mu m g: creep speed %.3g m/s\n", v);
        EXPECT_GE(v, 0.0);
        EXPECT_LT(v, 1e-3); // below frictionVelocityEps: stuck
    }
    {
        auto sim = test::makeSimulation(slidingScene(0.0, 1.5 * threshold));
        const double v1 = velocityAfter(*sim, 50);
        const double v2 = velocityAfter(*sim, 200);
        const double acceleration = (v2 - v1) / (200 * dt);
        std::printf("push 1.5 mu m g: acceleration %.6g m/s^2, expected %.6g\n", acceleration, 0.5 * mu * g);
        EXPECT_NEAR(acceleration / (0.5 * mu * g), 1.0, 0.03);
    }
}

TEST(ObstacleFriction, FrictionPotentialDerivatives) {
    // eps = frictionVelocityEps * h = 1e-4 m: tangential moves of 3e-5 m stick, of 1e-3 m slide.
    auto sim = test::makeSimulation(slidingScene(0.0, 0.0));
    MechanicalSystem& system = test::firstSystem(*sim);
    Configuration q0;
    DofVector v;
    system.gather(q0, v);
    system.beginStep(q0, 0.1); // eps = 1e-3 m/s * 0.1 s = 1e-4 m
    const auto& contact = test::componentAt<ObstacleContact>(*sim, "/contact");
    testing::CheckOptions options;
    options.step = 1e-8;
    for (double amplitude : {3e-5, 1e-3}) {
        for (unsigned seed = 1; seed <= 5; ++seed) {
            Configuration q = testing::perturbed(system, q0, amplitude, seed);
            q.q[2] = q0.q[2] + 1e-5 * (seed % 3 - 1.0); // tangential moves; stay in contact
            const testing::DerivativeCheck r = testing::checkForceField(contact, system, q, options);
            EXPECT_TRUE(r.passed) << "amplitude " << amplitude << " seed " << seed << ": force error " << r.forceError
                                  << ", stiffness error " << r.stiffnessError << "; worst " << r.worst;
            // Friction opposes the tangential displacement.
            DofVector f = DofVector::Zero(system.dofCount());
            contact.addForce(q, f);
            EXPECT_LT(f[0] * (q.q[0] - q0.q[0]), 0.0);
        }
    }
}

// Friction and penalty together on Rigid3 frames and edge samples pressed
// on the cylinder's side and a table top, at step displacements that stick
// and that slide.
TEST(ObstacleFriction, RigidEdgeSamplesDerivatives) {
    auto sim = test::makeSimulation(R"(
<Node name="root" gravity="0 0 -9.81">
  <EulerImplicitSolver/> <SparseLDLSolver/>
  <CylinderObstacle name="cylinder" center="0 0 0.05" radius="0.025" height="0.1"/>
  <BoxObstacle name="table" center="0 0 -0.01" halfExtents="0.2 0.2 0.01"/>
  <MechanicalObject template="Rigid3d" name="frames"
      position="0.0262 0 0.03 0 0 0 1  0.0258 0.006 0.031 0 0 0.1 0.995  0.03 0.01 0.001 0 0 0 1"/>
  <MeshTopology edges="0 1  1 2"/>
  <UniformMass totalMass="0.01"/>
  <ObstacleContactForceField name="contact" obstacles="@cylinder @table" contactRadius="1.55e-3" stiffness="1e4"
                             samplesPerEdge="2" friction="0.6"/>
</Node>)");
    MechanicalSystem& system = test::firstSystem(*sim);
    Configuration q0;
    DofVector v;
    system.gather(q0, v);
    system.beginStep(q0, 0.1); // eps = 1e-4 m
    const auto& contact = test::componentAt<ObstacleContact>(*sim, "/contact");
    EXPECT_GE(contact.d_activeContacts.value(), 4u);
    testing::CheckOptions options;
    options.step = 1e-8;
    for (double amplitude : {2e-5, 4e-4})
        for (unsigned seed = 1; seed <= 4; ++seed) {
            const Configuration q = testing::perturbed(system, q0, amplitude, seed);
            const testing::DerivativeCheck r = testing::checkForceField(contact, system, q, options);
            EXPECT_TRUE(r.passed) << "amplitude " << amplitude << " seed " << seed << ": force error " << r.forceError
                                  << ", stiffness error " << r.stiffnessError << "; worst " << r.worst;
        }
}

} // namespace
} // namespace flexgraph
