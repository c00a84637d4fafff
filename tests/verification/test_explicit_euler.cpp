// EulerExplicitSolver against closed forms:
//  - symplectic Euler on a harmonic oscillator follows its exact discrete
//    solution u_n = u0 cos(n theta) + B sin(n theta), cos theta = 1 - (w h)^2 / 2,
//    keeps the quadratic invariant E~ = E - h k u v / 2 exactly and so
//    bounds the energy error by the factor 1 +- w h / 2;
//  - forward Euler multiplies the oscillator's energy by exactly 1 + (w h)^2
//    per step;
//  - a falling mass: x_n = x0 + h^2 g n (n + 1) / 2 (symplectic) or
//    n (n - 1) / 2 (forward), v_n = n h g;
//  - a consistent mass (MeshMatrixMass, with the linear solver; without one
//    the scene is refused) and a mass on a mapped state (J^T M J, a block per
//    frame) under gravity alone fall at g exactly;
//  - a rigid body with a non-diagonal world inertia spins about a principal
//    axis at constant rate;
//  - fixed points stay, runs are bit-identical.

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include <gtest/gtest.h>

#include "components/state/MechanicalObject.h"
#include "framework/core/Error.h"
#include "framework/core/Text.h"

#include "support/TestScene.h"

namespace flexgraph {
namespace {

constexpr double m = 0.5, k = 200, u0 = 0.1; // omega = 20 rad/s

/// Mass m on a spring k (rest length 1) to a fixed point, stretched by u0 along x.
std::string oscillator(double h, bool symplectic) {
    return R"(<Node name="root" gravity="0 0 0" dt=")" + text::formatDouble(h) + R"(">
  <EulerExplicitSolver symplectic=")" +
           (symplectic ? "true" : "false") + R"("/>
  <MechanicalObject name="dofs" position="0 0 0  1.1 0 0"/>
  <UniformMass vertexMass="0.5"/>
  <FixedProjectiveConstraint indices="0"/>
  <SpringForceField spring="0 1 200 0 1"/>
</Node>)";
}

struct Oscillator {
    double u, v;
};

Oscillator readOscillator(Simulation& sim) {
    const auto& dofs = test::componentAt<MechanicalObject3>(sim, "/dofs");
    return {dofs.d_position.value()[1].x() - 1.0, dofs.d_velocity.value()[1].x()};
}

double energy(const Oscillator& o) {
    return 0.5 * m * o.v * o.v + 0.5 * k * o.u * o.u;
}

TEST(ExplicitEuler, SymplecticOscillatorFollowsItsExactDiscreteSolution) {
    const double h = 0.01, w = std::sqrt(k / m), wh = w * h;
    const double theta = std::acos(1 - 0.5 * wh * wh);
    const double b = -u0 * 0.5 * wh * wh / std::sin(theta); // from u_1 = (1 - (w h)^2) u0
    auto sim = test::makeSimulation(oscillator(h, true));
    const double e0 = energy(readOscillator(*sim));
    ASSERT_NEAR(e0, 0.5 * k * u0 * u0, 1e-14);
    double largestError = 0, lowest = e0, highest = e0;
    for (int n = 1; n <= 2000; ++n) {
        sim->step();
        const Oscillator o = readOscillator(*sim);
        const double exact = u0 * std::cos(n * theta) + b * std::sin(n * theta);
        largestError = std::max(largestError, std::abs(o.u - exact));
        // The invariant of the symplectic map, E - h k u v / 2 (u, v after the step).
        EXPECT_NEAR(energy(o) - 0.5 * h * k * o.u * o.v, e0, 1e-12 * e0) << "step " << n;
        lowest = std::min(lowest, energy(o));
        highest = std::max(highest, energy(o));
    }
    RecordProperty("largestError", text::formatDouble(largestError));
    RecordProperty("energyBand", text::formatDouble((highest - lowest) / e0));
    EXPECT_LT(largestError, 1e-11 * u0);
    // |E - E~| <= (w h / 2) E: bounded, no drift over 2000 steps (64 periods).
    EXPECT_GE(lowest, e0 / (1 + 0.5 * wh) * (1 - 1e-12));
    EXPECT_LE(highest, e0 / (1 - 0.5 * wh) * (1 + 1e-12));
    EXPECT_GT(highest - lowest, 0.1 * wh * e0); // the bound is nearly reached: the test sees the oscillation
}

TEST(ExplicitEuler, ForwardEulerGrowsTheEnergyByOnePlusOmegaDtSquaredPerStep) {
    const double h = 0.002, wh = std::sqrt(k / m) * h;
    auto sim = test::makeSimulation(oscillator(h, false));
    double previous = energy(readOscillator(*sim)), worst = 0;
    for (int n = 1; n <= 500; ++n) {
        sim->step();
        const double e = energy(readOscillator(*sim));
        EXPECT_NEAR(e / previous, 1 + wh * wh, 1e-12) << "step " << n;
        worst = std::max(worst, std::abs(e / previous - (1 + wh * wh)));
        previous = e;
    }
    RecordProperty("largestRatioError", text::formatDouble(worst));
}

std::string fallingPoint(bool symplectic) {
    return std::string(R"(<Node name="root" gravity="0 0 -9.81" dt="0.01">
  <EulerExplicitSolver symplectic=")") +
           (symplectic ? "1" : "0") + R"("/>
  <MechanicalObject name="dofs" position="0 0 1  3 0 0" velocity="0 0 0  5 5 5"/>
  <UniformMass vertexMass="2"/>
  <FixedProjectiveConstraint indices="1"/>
</Node>)";
}

TEST(ExplicitEuler, FallingMassFollowsTheDiscreteParabola) {
    for (const bool symplectic : {true, false}) {
        auto sim = test::makeSimulation(fallingPoint(symplectic));
        const auto& dofs = test::componentAt<MechanicalObject3>(*sim, "/dofs");
        const double h = 0.01, g = -9.81;
        for (int n = 1; n <= 100; ++n) {
            sim->step();
            const double steps = symplectic ? 0.5 * n * (n + 1) : 0.5 * n * (n - 1);
            EXPECT_NEAR(dofs.d_position.value()[0].z(), 1 + h * h * g * steps, 1e-12) << n;
            EXPECT_NEAR(dofs.d_velocity.value()[0].z(), n * h * g, 1e-12) << n;
            // The fixed point stays, whatever its initial velocity.
            EXPECT_EQ(dofs.d_position.value()[1], Vec3(3, 0, 0));
            EXPECT_EQ(dofs.d_velocity.value()[1], Vec3::Zero());
        }
    }
}

const char* const consistentMass = R"(<Node name="root" gravity="0 -9.81 0" dt="0.01">
  <EulerExplicitSolver/>
  LINEAR
  <MechanicalObject name="dofs" position="0 0 0  1 0 0  0 1 0  0 0 1  1 1 1"/>
  <MeshTopology tetrahedra="0 1 2 3  1 2 3 4"/>
  <MeshMatrixMass massDensity="1000"/>
</Node>)";

TEST(ExplicitEuler, ConsistentMassFallsAtGWithTheLinearSolver) {
    std::string xml = consistentMass;
    xml.replace(xml.find("LINEAR"), 6, "<SparseLDLSolver/>");
    auto sim = test::makeSimulation(xml);
    const auto& dofs = test::componentAt<MechanicalObject3>(*sim, "/dofs");
    const auto start = dofs.d_position.value();
    for (int n = 1; n <= 50; ++n)
        sim->step();
    // M a = M (1 (x) g) has the solution a = g at every node (rows of M sum to the lumped masses).
    const double drop = -9.81 * 0.01 * 0.01 * 0.5 * 50 * 51;
    for (std::size_t i = 0; i < start.size(); ++i) {
        EXPECT_NEAR(dofs.d_position.value()[i].y(), start[i].y() + drop, 1e-11) << i;
        EXPECT_NEAR(dofs.d_position.value()[i].x(), start[i].x(), 1e-12) << i;
    }
}

TEST(ExplicitEuler, ConsistentMassWithoutLinearSolverIsRefused) {
    std::string xml = consistentMass;
    xml.replace(xml.find("LINEAR"), 6, "");
    try {
        test::makeSimulation(xml);
        FAIL() << "a non-diagonal mass without a linear solver was accepted";
    } catch (const SceneError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("test.xml:2"), std::string::npos) << what;
        EXPECT_NE(what.find("/root/EulerExplicitSolver"), std::string::npos) << what;
        EXPECT_NE(what.find("the mass matrix is not diagonal"), std::string::npos) << what;
    }
}

// A rigid body whose mass sits on mapped points: J^T M J couples its
// translation and rotation (one node's 6 x 6 block, inverted without a
// linear solver). Under gravity alone it translates at g and does not turn.
TEST(ExplicitEuler, MassOnAMappedStateFallsAtG) {
    auto sim = test::makeSimulation(R"(<Node name="root" gravity="0 0 -9.81" dt="0.01">
  <EulerExplicitSolver/>
  <MechanicalObject name="body" template="Rigid3d" position="0 0 0 0 0 0 1"/>
  <Node name="corners">
    <MechanicalObject position="0.3 0 0  0 0.2 0  0 0 0.1  -0.1 -0.1 -0.1"/>
    <RigidMapping/>
    <UniformMass vertexMass="0.25"/>
  </Node>
</Node>)");
    const auto& body = test::componentAt<MechanicalObjectRigid3>(*sim, "/body");
    for (int n = 1; n <= 40; ++n)
        sim->step();
    const Rigid3 pose = body.d_position.value()[0];
    EXPECT_NEAR(pose.center.z(), -9.81 * 1e-4 * 0.5 * 40 * 41, 1e-11);
    EXPECT_NEAR(pose.center.x(), 0, 1e-12);
    EXPECT_NEAR(pose.orientation.angularDistance(Quat::Identity()), 0, 1e-12);
}

// A rigid body turned 45 degrees about z with unequal inertia: its world
// inertia R I R^T is not diagonal (a 3 x 3 block, no linear solver needed).
// Spinning about its principal axis z it feels no gyroscopic torque: the
// angular velocity stays, and the frame turns by w t.
TEST(ExplicitEuler, RigidBodySpinsAboutAPrincipalAxis) {
    auto sim = test::makeSimulation(R"(<Node name="root" gravity="0 0 0" dt="0.001">
  <EulerExplicitSolver/>
  <MechanicalObject name="frame" template="Rigid3d" position="0 0 0 0 0 0.3826834 0.9238795"
                    velocity="0.5 0 0 0 0 2"/>
  <UniformMass vertexMass="2 1 [0.3 0 0,0 0.1 0,0 0 0.2]"/>
</Node>)");
    const auto& frame = test::componentAt<MechanicalObjectRigid3>(*sim, "/frame");
    for (int n = 0; n < 500; ++n)
        sim->step();
    const Vec6 v = frame.d_velocity.value()[0];
    EXPECT_LT((v - (Vec6() << 0.5, 0, 0, 0, 0, 2).finished()).norm(), 1e-12);
    const Rigid3 pose = frame.d_position.value()[0];
    EXPECT_NEAR(pose.center.x(), 0.25, 1e-12);
    const Quat expected = Quat(Eigen::AngleAxisd(std::numbers::pi / 4 + 1.0, Vec3::UnitZ()));
    EXPECT_NEAR(pose.orientation.angularDistance(expected), 0, 1e-6); // the position's 7 digits
}

TEST(ExplicitEuler, RunsAreBitIdentical) {
    const std::string xml = R"(<Node name="root" gravity="0 -9.81 0" dt="0.001">
  <EulerExplicitSolver/>
  <MechanicalObject name="dofs" position="0 0 0  0.1 0 0  0.2 0.01 0  0.3 0 0.02"/>
  <UniformMass vertexMass="0.1"/>
  <FixedProjectiveConstraint indices="0"/>
  <SpringForceField spring="0 1 100 0.5 0.1  1 2 100 0.5 0.1  2 3 100 0.5 0.1"/>
</Node>)";
    std::vector<Vec3> first;
    for (int run = 0; run < 2; ++run) {
        auto sim = test::makeSimulation(xml);
        for (int n = 0; n < 300; ++n)
            sim->step();
        const auto& x = test::componentAt<MechanicalObject3>(*sim, "/dofs").d_position.value();
        if (run == 0)
            first = x;
        else
            EXPECT_EQ(x, first);
    }
}

} // namespace
} // namespace flexgraph
