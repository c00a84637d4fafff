// Newton with factorisation reuse (NewtonRaphsonSolver reuseFactorization,
// chord steps with the last factor) against plain Newton: a soft rubber
// cantilever of 20 beam elements, clamped at one end, falls under gravity
// and swings through large rotations for 0.5 s (backward Euler, dt = 5 ms).
// Both runs use the same stopping tests, so they follow the same trajectory
// to the solver's tolerance, while the reusing one factorises far less
// often. Each run is deterministic.

#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "components/state/MechanicalObject.h"
#include "framework/solvers/LinearSolver.h"

#include "support/BeamScenes.h"
#include "support/TestScene.h"

namespace flexgraph {
namespace {

constexpr int elements = 20;
constexpr double length = 0.2; // m

std::string fallingCantilever(double reuse) {
    std::vector<Rigid3> frames(elements + 1);
    std::string lines;
    for (int i = 0; i <= elements; ++i) {
        frames[i].center = Vec3(length * i / elements, 0, 0);
        frames[i].orientation = Quat::Identity();
        if (i < elements)
            lines += std::to_string(i) + " " + std::to_string(i + 1) + " ";
    }
    return R"(<Node name="root" gravity="0 0 -9.81" dt="0.005">
  <EulerImplicitSolver rayleighMass="0.5"/>
  <NewtonRaphsonSolver reuseFactorization=")" +
           std::to_string(reuse) + R"("/>
  <SparseLDLSolver name="linear"/>
  <MechanicalObject template="Rigid3d" name="frames" position=")" +
           test::framesText(frames) + R"("/>
  <MeshTopology lines=")" +
           lines + R"("/>
  <BeamFEMForceField youngModulus="4e6" poissonRatio="0.45" radius="2e-3"/>
  <BeamMass massDensity="1150"/>
  <FixedProjectiveConstraint indices="0"/>
</Node>)";
}

struct Trajectory {
    std::vector<Rigid3> frames;
    long newtonIterations = 0;
    int factorizations = 0;
};

Trajectory simulate(double reuse) {
    auto sim = test::makeSimulation(fallingCantilever(reuse));
    for (int k = 0; k < 100; ++k)
        sim->step();
    Trajectory r;
    r.frames = test::componentAt<MechanicalObjectRigid3>(*sim, "/frames").d_position.value();
    r.newtonIterations = sim->statistics().newtonIterations;
    r.factorizations = test::componentAt<LinearSolver>(*sim, "/linear").factorizationCount();
    return r;
}

TEST(NewtonReuse, ChordStepsFollowTheSameTrajectoryWithFewerFactorisations) {
    const Trajectory plain = simulate(0), reusing = simulate(0.1);
    // The tip has fallen and swung far: a large-rotation test.
    const Vec3 tip = plain.frames.back().center;
    EXPECT_LT(tip.z(), -0.05) << "the tip should have fallen";
    double worst = 0, worstAngle = 0;
    for (std::size_t i = 0; i < plain.frames.size(); ++i) {
        worst = std::max(worst, (plain.frames[i].center - reusing.frames[i].center).norm());
        worstAngle = std::max(worstAngle, plain.frames[i].orientation.angularDistance(reusing.frames[i].orientation));
    }
    std::printf("plain: %ld iterations, %d factorisations; reuse: %ld iterations, %d factorisations; "
                "largest difference %.2e m, %.2e rad\n",
                plain.newtonIterations, plain.factorizations, reusing.newtonIterations, reusing.factorizations, worst,
                worstAngle);
    EXPECT_LT(worst, 1e-7);      // m, of a tip travel of ~0.1 m (measured 8.8e-9)
    EXPECT_LT(worstAngle, 1e-6); // measured 1.8e-7
    EXPECT_LT(reusing.factorizations, plain.factorizations / 2);
}

TEST(NewtonReuse, RunsAreDeterministic) {
    const Trajectory first = simulate(0.1), again = simulate(0.1);
    ASSERT_EQ(first.frames.size(), again.frames.size());
    for (std::size_t i = 0; i < first.frames.size(); ++i) {
        EXPECT_EQ(first.frames[i].center, again.frames[i].center) << i;
        EXPECT_EQ(first.frames[i].orientation.coeffs(), again.frames[i].orientation.coeffs()) << i;
    }
    EXPECT_EQ(first.factorizations, again.factorizations);
}

} // namespace
} // namespace flexgraph
