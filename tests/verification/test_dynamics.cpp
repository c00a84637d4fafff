// Backward Euler (EulerImplicitSolver) against analytic dynamics:
//  - a damped mass-spring loses energy at every step;
//  - undamped, with small steps, it oscillates with period 2 pi sqrt(m/k);
//  - a rigid frame spins freely at constant angular velocity, and on a
//    rotational spring oscillates with period 2 pi sqrt(I/k_a);
//  - the incremental potential's gradient is its derivative (finite differences).

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "components/state/MechanicalObject.h"
#include "framework/solvers/Objectives.h"

#include "support/TestScene.h"

namespace flexgraph {
namespace {

constexpr double pi = std::numbers::pi;

/// Mass m on a spring of stiffness k to a fixed point, stretched by 0.1 m along x.
std::string oscillator(double dt, double rayleighMass, double rayleighStiffness) {
    return R"(<Node name="root" gravity="0 0 0" dt=")" + std::to_string(dt) + R"(">
  <EulerImplicitSolver rayleighMass=")" +
           std::to_string(rayleighMass) + R"(" rayleighStiffness=")" + std::to_string(rayleighStiffness) + R"("/>
  <NewtonRaphsonSolver absoluteResidualStoppingThreshold="1e-12"/>
  <SparseLDLSolver/>
  <MechanicalObject name="dofs" position="0 0 0  1.1 0 0"/>
  <UniformMass vertexMass="0.5"/>
  <FixedProjectiveConstraint indices="0"/>
  <SpringForceField spring="0 1 200 0 1"/>
</Node>)";
}

TEST(Dynamics, DampedOscillatorLosesEnergyMonotonically) {
    auto sim = test::makeSimulation(oscillator(0.01, 0.5, 0.002));
    double previous = sim->totalEnergy();
    ASSERT_NEAR(previous, 0.5 * 200 * 0.01, 1e-12);
    for (int step = 0; step < 300; ++step) {
        sim->step();
        const double e = sim->totalEnergy();
        EXPECT_LT(e, previous) << "step " << step;
        previous = e;
    }
    EXPECT_LT(previous, 0.01 * 0.5 * 200 * 0.01); // it has nearly stopped
}

TEST(Dynamics, UndampedOscillatorHasTheAnalyticPeriod) {
    const double m = 0.5, k = 200, period = 2 * pi * std::sqrt(m / k);
    const double dt = period / 2000;
    auto sim = test::makeSimulation(oscillator(dt, 0, 0));
    const auto& dofs = test::componentAt<MechanicalObject3>(*sim, "/dofs");
    // Times at which the displacement crosses zero going down, interpolated.
    std::vector<double> crossings;
    double previous = dofs.d_position.value()[1].x() - 1.0;
    while (crossings.size() < 4 && sim->time() < 10 * period) {
        sim->step();
        const double u = dofs.d_position.value()[1].x() - 1.0;
        if (previous > 0 && u <= 0)
            crossings.push_back(sim->time() - dt * u / (u - previous));
        previous = u;
    }
    ASSERT_EQ(crossings.size(), 4u);
    const double measured = (crossings[3] - crossings[0]) / 3;
    EXPECT_NEAR(measured, period, 0.01 * period);
}

std::string rigidScene(const std::string& velocity, const std::string& extra) {
    return R"(<Node name="root" gravity="0 0 0" dt="0.001">
  <EulerImplicitSolver/>
  <NewtonRaphsonSolver absoluteResidualStoppingThreshold="1e-13"/>
  <SparseLDLSolver/>
  <MechanicalObject name="frame" template="Rigid3d" position="0 0 0 0 0 0 1" velocity=")" +
           velocity + R"("/>
  <UniformMass vertexMass="2 1 [0.5 0 0,0 0.5 0,0 0 0.5]"/>
  )" + extra +
           "\n</Node>";
}

TEST(Dynamics, FreeRigidFrameSpinsAtConstantRate) {
    auto sim = test::makeSimulation(rigidScene("0 0 0  0 0 3", ""));
    for (int i = 0; i < 1000; ++i)
        sim->step();
    const auto& frame = test::componentAt<MechanicalObjectRigid3>(*sim, "/frame");
    const Vec6 v = frame.d_velocity.value()[0];
    EXPECT_NEAR(v[5], 3.0, 1e-9);
    // After 1 s at 3 rad/s about z the frame has turned by 3 rad.
    const Quat q = frame.d_position.value()[0].orientation;
    const Quat expected(Eigen::AngleAxisd(3.0, Vec3::UnitZ()));
    EXPECT_NEAR(q.angularDistance(expected), 0.0, 1e-9);
}

TEST(Dynamics, RigidTorsionSpringHasTheAnalyticPeriod) {
    // I = m * 0.5 = 1 kg m^2 about z, k_a = 4 N m/rad: period pi.
    const double period = 2 * pi * std::sqrt(1.0 / 4.0);
    auto sim = test::makeSimulation(
        rigidScene("0 0 0  0 0 0.2", "<RestShapeSpringsForceField stiffness=\"10\" angularStiffness=\"4\"/>"));
    const auto& frame = test::componentAt<MechanicalObjectRigid3>(*sim, "/frame");
    std::vector<double> crossings;
    double previous = 0;
    while (crossings.size() < 3 && sim->time() < 5 * period) {
        sim->step();
        const double angle = rotation::logMap(frame.d_position.value()[0].orientation).z();
        if (previous > 0 && angle <= 0)
            crossings.push_back(sim->time() - 0.001 * angle / (angle - previous));
        previous = angle;
    }
    ASSERT_EQ(crossings.size(), 3u);
    EXPECT_NEAR((crossings[2] - crossings[0]) / 2, period, 0.01 * period);
}

// The incremental potential minimised by each step has a consistent
// gradient, rotations, damping and gyroscopic terms included.
TEST(Dynamics, IncrementalPotentialGradientMatchesFiniteDifferences) {
    auto sim = test::makeSimulation(R"(<Node name="root" gravity="0 -9.81 0">
  <EulerImplicitSolver rayleighMass="0.3" rayleighStiffness="0.01"/>
  <SparseLDLSolver/>
  <Node name="points">
    <MechanicalObject position="0 0 0  1 0 0  1 1 0" velocity="0.1 0 0  0 0.2 0  0 0 0.3"/>
    <UniformMass vertexMass="0.2"/>
    <SpringForceField spring="0 1 50 0.4 1  1 2 30 0 0.8"/>
  </Node>
  <Node name="frames">
    <MechanicalObject template="Rigid3d" position="0 0 0 0 0 0 1  1 0 0 0 0.3826834 0 0.9238795"
                      velocity="0 0 0 1 2 3  0.1 0 0 0 0 -2"/>
    <UniformMass vertexMass="1 1 [0.3 0 0,0 0.2 0,0 0 0.1]"/>
    <RestShapeSpringsForceField stiffness="20" angularStiffness="5"/>
  </Node>
</Node>)");
    MechanicalSystem& system = test::firstSystem(*sim);
    Configuration q0, q;
    DofVector v0;
    system.gather(q0, v0);
    IncrementalPotential phi(system);
    const double h = 0.05;
    phi.beginStep(q0, v0, h, {0.3, 0.01});
    DofVector dx = DofVector::LinSpaced(system.dofCount(), -0.05, 0.07);
    system.retract(q0, dx, 1.0, q);
    DofVector g;
    phi.gradient(q, g);
    const double step = 1e-6;
    for (int d = 0; d < system.dofCount(); ++d) {
        DofVector e = DofVector::Zero(system.dofCount());
        e[d] = 1;
        Configuration plus, minus;
        system.retract(q, e, step, plus);
        system.retract(q, e, -step, minus);
        const double fd = (phi.value(plus) - phi.value(minus)) / (2 * step);
        EXPECT_NEAR(g[d], fd, 1e-6 * std::max(1.0, std::abs(fd))) << system.describeDof(d);
    }
}

} // namespace
} // namespace flexgraph
